target: fig3
quality: paper
seconds: 8.028952481
threads: 2
