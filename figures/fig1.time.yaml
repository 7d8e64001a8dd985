target: fig1
quality: paper
seconds: 13.504157013
threads: 2
