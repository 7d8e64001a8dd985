target: validation
quality: paper
seconds: 12.468928668
threads: 2
