target: fig1
quality: paper
seconds: 14.704784672
threads: 2
