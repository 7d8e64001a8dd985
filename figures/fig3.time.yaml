target: fig3
quality: paper
seconds: 3.968480254
threads: 2
