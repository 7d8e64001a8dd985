target: sweep_gamma
quality: paper
seconds: 88.429826068
threads: 2
