target: fig2
quality: paper
seconds: 33.471541435
threads: 2
