target: fig3
quality: paper
seconds: 6.173778513
threads: 2
