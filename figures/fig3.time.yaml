target: fig3
quality: paper
seconds: 6.017005436
threads: 2
