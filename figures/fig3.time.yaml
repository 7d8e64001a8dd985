target: fig3
quality: paper
seconds: 11.810171535
threads: 2
