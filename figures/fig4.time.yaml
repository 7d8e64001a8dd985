target: fig4
quality: paper
seconds: 8.266426341
threads: 2
