target: system
quality: paper
seconds: 1.164059778
threads: 2
