target: validation
quality: paper
seconds: 21.065669847
threads: 2
