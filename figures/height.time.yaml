target: height
quality: paper
seconds: 79.991818493
threads: 2
