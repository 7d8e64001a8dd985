target: height
quality: paper
seconds: 75.471987847
threads: 2
