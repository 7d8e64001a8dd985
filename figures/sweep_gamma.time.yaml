target: sweep_gamma
quality: paper
seconds: 75.943402273
threads: 2
