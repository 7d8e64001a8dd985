target: fig4
quality: paper
seconds: 10.99430998
threads: 2
