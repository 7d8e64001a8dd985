target: fig4
quality: paper
seconds: 17.214946707
threads: 2
