target: sweep_gamma
quality: paper
seconds: 80.297586585
threads: 2
