target: height
quality: paper
seconds: 145.266883294
threads: 2
