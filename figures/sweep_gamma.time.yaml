target: sweep_gamma
quality: paper
seconds: 47.521102642
threads: 2
