target: validation
quality: paper
seconds: 19.448422174
threads: 2
