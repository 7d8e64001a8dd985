target: fig2
quality: paper
seconds: 35.95647539
threads: 2
