target: sweep_gamma
quality: paper
seconds: 18.838766145
threads: 2
