target: fig3
quality: paper
seconds: 7.153275371
threads: 2
