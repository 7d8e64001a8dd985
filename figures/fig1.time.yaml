target: fig1
quality: paper
seconds: 11.463167516
threads: 2
