target: sweep_gamma
quality: paper
seconds: 51.602216696
threads: 2
