target: validation
quality: paper
seconds: 18.345631344
threads: 2
