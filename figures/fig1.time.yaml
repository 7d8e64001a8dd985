target: fig1
quality: paper
seconds: 12.669980801
threads: 2
