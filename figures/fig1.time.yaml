target: fig1
quality: paper
seconds: 11.65086336
threads: 2
