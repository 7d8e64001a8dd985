target: height
quality: paper
seconds: 53.285012868
threads: 2
