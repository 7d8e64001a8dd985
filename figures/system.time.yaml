target: system
quality: paper
seconds: 0.985784284
threads: 2
