target: fig3
quality: paper
seconds: 10.891853902
threads: 2
