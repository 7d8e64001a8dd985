target: height
quality: paper
seconds: 76.672331172
threads: 2
