target: fig2
quality: paper
seconds: 53.730489482
threads: 2
