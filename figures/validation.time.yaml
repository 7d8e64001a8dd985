target: validation
quality: paper
seconds: 19.622147486
threads: 2
