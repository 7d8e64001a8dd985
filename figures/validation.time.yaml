target: validation
quality: paper
seconds: 15.061797564999999
threads: 2
