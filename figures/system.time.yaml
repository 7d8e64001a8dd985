target: system
quality: paper
seconds: 2.314818782
threads: 2
