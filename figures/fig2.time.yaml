target: fig2
quality: paper
seconds: 25.124659645
threads: 2
