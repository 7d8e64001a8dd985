target: fig1
quality: paper
seconds: 9.344167313
threads: 2
