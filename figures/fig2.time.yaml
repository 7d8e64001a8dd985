target: fig2
quality: paper
seconds: 21.233592815
threads: 2
