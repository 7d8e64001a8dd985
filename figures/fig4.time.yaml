target: fig4
quality: paper
seconds: 7.366398229
threads: 2
