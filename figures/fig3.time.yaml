target: fig3
quality: paper
seconds: 6.260603466
threads: 2
