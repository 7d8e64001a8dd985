target: fig3
quality: paper
seconds: 4.5672742379999995
threads: 2
