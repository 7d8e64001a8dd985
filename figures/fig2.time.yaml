target: fig2
quality: paper
seconds: 23.798257442
threads: 2
