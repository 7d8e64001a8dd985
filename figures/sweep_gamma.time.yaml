target: sweep_gamma
quality: paper
seconds: 65.66576734
threads: 2
