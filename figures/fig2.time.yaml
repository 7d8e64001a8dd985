target: fig2
quality: paper
seconds: 26.954407196
threads: 2
