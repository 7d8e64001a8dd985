target: sweep_gamma
quality: paper
seconds: 54.864095782
threads: 2
