target: system
quality: paper
seconds: 1.221858656
threads: 2
