target: fig1
quality: paper
seconds: 9.272407425
threads: 2
