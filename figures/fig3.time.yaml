target: fig3
quality: paper
seconds: 6.816085735
threads: 2
