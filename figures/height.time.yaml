target: height
quality: paper
seconds: 56.977783173
threads: 2
