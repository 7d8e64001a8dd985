target: fig3
quality: paper
seconds: 7.094828511
threads: 2
