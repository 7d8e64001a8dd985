target: fig4
quality: paper
seconds: 28.219491161
threads: 2
