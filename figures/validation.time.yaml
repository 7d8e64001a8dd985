target: validation
quality: paper
seconds: 15.125655655
threads: 2
