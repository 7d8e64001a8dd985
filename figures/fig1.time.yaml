target: fig1
quality: paper
seconds: 27.312497453
threads: 2
