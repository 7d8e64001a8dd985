target: sweep_gamma
quality: paper
seconds: 46.886690573
threads: 2
