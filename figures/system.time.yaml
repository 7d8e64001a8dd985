target: system
quality: paper
seconds: 1.43182739
threads: 2
