target: system
quality: paper
seconds: 0.971871444
threads: 2
