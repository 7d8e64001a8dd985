target: sweep_gamma
quality: paper
seconds: 56.464409722
threads: 2
