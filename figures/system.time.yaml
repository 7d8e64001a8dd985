target: system
quality: paper
seconds: 1.772983466
threads: 2
