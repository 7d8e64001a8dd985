target: validation
quality: paper
seconds: 26.427886329
threads: 2
