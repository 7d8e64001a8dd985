target: sweep_gamma
quality: paper
seconds: 48.409506785
threads: 2
