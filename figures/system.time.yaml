target: system
quality: paper
seconds: 1.055779314
threads: 2
