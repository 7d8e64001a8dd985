target: fig1
quality: paper
seconds: 12.585655438
threads: 2
