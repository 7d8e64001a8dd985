target: sweep_gamma
quality: paper
seconds: 61.95267029
threads: 2
