target: fig3
quality: paper
seconds: 5.288602378
threads: 2
