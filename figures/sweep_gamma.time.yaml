target: sweep_gamma
quality: paper
seconds: 62.34766079
threads: 2
