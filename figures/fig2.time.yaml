target: fig2
quality: paper
seconds: 50.041117593
threads: 2
