target: fig1
quality: paper
seconds: 31.189304045
threads: 2
