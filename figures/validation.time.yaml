target: validation
quality: paper
seconds: 22.682881672
threads: 2
