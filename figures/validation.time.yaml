target: validation
quality: paper
seconds: 13.695732286
threads: 2
