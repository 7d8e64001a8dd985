target: fig3
quality: paper
seconds: 5.8340207809999995
threads: 2
