target: height
quality: paper
seconds: 60.109907672
threads: 2
