target: validation
quality: paper
seconds: 12.724531037
threads: 2
