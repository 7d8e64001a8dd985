target: fig4
quality: paper
seconds: 15.016900861
threads: 2
