target: system
quality: paper
seconds: 1.5530642540000001
threads: 2
