target: fig4
quality: paper
seconds: 15.3092016
threads: 2
