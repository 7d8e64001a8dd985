target: sweep_gamma
quality: paper
seconds: 79.126788562
threads: 2
