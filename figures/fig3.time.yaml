target: fig3
quality: paper
seconds: 6.847323706
threads: 2
