target: validation
quality: paper
seconds: 19.811271435
threads: 2
