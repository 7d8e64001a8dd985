target: height
quality: paper
seconds: 60.359848562
threads: 2
