target: height
quality: paper
seconds: 137.447450835
threads: 2
