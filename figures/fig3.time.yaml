target: fig3
quality: paper
seconds: 4.787219901
threads: 2
