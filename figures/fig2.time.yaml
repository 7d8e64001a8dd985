target: fig2
quality: paper
seconds: 28.192576745
threads: 2
