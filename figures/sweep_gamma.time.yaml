target: sweep_gamma
quality: paper
seconds: 63.425131883
threads: 2
