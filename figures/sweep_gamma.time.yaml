target: sweep_gamma
quality: paper
seconds: 75.724642393
threads: 2
