target: fig4
quality: paper
seconds: 12.668639851
threads: 2
