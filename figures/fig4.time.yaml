target: fig4
quality: paper
seconds: 8.86465929
threads: 2
