target: fig2
quality: paper
seconds: 26.404216888
threads: 2
