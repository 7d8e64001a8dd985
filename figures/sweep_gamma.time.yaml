target: sweep_gamma
quality: paper
seconds: 61.833711673
threads: 2
