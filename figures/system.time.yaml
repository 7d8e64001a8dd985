target: system
quality: paper
seconds: 1.307108295
threads: 2
