target: system
quality: paper
seconds: 1.431856896
threads: 2
