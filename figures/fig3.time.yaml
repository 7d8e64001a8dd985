target: fig3
quality: paper
seconds: 4.47071821
threads: 2
