target: validation
quality: paper
seconds: 24.741211536
threads: 2
