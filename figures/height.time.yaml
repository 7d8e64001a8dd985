target: height
quality: paper
seconds: 74.172298484
threads: 2
