target: system
quality: paper
seconds: 1.5166383570000002
threads: 2
