target: height
quality: paper
seconds: 69.947307226
threads: 2
