target: fig2
quality: paper
seconds: 21.103145534
threads: 2
