target: system
quality: paper
seconds: 1.442488714
threads: 2
