target: fig1
quality: paper
seconds: 9.610068334
threads: 2
