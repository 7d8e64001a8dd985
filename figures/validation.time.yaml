target: validation
quality: paper
seconds: 18.284290922
threads: 2
