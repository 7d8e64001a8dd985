target: system
quality: paper
seconds: 0.915152293
threads: 2
