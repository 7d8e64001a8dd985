target: sweep_gamma
quality: paper
seconds: 118.078114082
threads: 2
