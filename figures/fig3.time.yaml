target: fig3
quality: paper
seconds: 4.241411269
threads: 2
