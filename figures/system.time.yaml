target: system
quality: paper
seconds: 1.431258109
threads: 2
