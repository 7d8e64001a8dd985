target: fig1
quality: paper
seconds: 13.042425655
threads: 2
