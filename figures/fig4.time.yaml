target: fig4
quality: paper
seconds: 7.791941234
threads: 2
