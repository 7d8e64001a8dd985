target: validation
quality: paper
seconds: 14.073487881
threads: 2
