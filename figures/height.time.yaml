target: height
quality: paper
seconds: 69.451435969
threads: 2
