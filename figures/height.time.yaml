target: height
quality: paper
seconds: 114.481675387
threads: 2
