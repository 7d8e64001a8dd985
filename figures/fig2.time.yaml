target: fig2
quality: paper
seconds: 18.507118418
threads: 2
