target: fig2
quality: paper
seconds: 32.435792004
threads: 2
