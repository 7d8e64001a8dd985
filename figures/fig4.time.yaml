target: fig4
quality: paper
seconds: 6.863487016
threads: 2
