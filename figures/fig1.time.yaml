target: fig1
quality: paper
seconds: 15.60119553
threads: 2
