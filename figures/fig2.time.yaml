target: fig2
quality: paper
seconds: 29.663777576
threads: 2
