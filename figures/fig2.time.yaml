target: fig2
quality: paper
seconds: 26.485698262
threads: 2
