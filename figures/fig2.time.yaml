target: fig2
quality: paper
seconds: 20.226445717
threads: 2
