target: fig4
quality: paper
seconds: 14.161888786
threads: 2
