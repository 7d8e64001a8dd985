target: fig4
quality: paper
seconds: 9.740808204
threads: 2
