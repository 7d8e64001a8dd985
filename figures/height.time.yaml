target: height
quality: paper
seconds: 102.72389017
threads: 2
