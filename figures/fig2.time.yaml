target: fig2
quality: paper
seconds: 30.054618857
threads: 2
