target: system
quality: paper
seconds: 1.522079618
threads: 2
