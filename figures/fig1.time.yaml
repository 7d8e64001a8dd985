target: fig1
quality: paper
seconds: 8.07461483
threads: 2
