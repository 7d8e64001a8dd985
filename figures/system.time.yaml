target: system
quality: paper
seconds: 3.230889263
threads: 2
