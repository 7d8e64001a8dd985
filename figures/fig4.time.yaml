target: fig4
quality: paper
seconds: 7.6449849
threads: 2
