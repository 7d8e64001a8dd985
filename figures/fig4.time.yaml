target: fig4
quality: paper
seconds: 18.138231497
threads: 2
