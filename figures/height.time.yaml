target: height
quality: paper
seconds: 66.207454406
threads: 2
