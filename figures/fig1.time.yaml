target: fig1
quality: paper
seconds: 12.692220978
threads: 2
