target: height
quality: paper
seconds: 48.522416362
threads: 2
