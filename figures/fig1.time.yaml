target: fig1
quality: paper
seconds: 10.831452388
threads: 2
