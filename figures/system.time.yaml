target: system
quality: paper
seconds: 0.866345814
threads: 2
