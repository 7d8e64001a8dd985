target: fig4
quality: paper
seconds: 7.263355452
threads: 2
