target: validation
quality: paper
seconds: 27.604282458
threads: 2
