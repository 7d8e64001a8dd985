target: fig4
quality: paper
seconds: 9.803428646
threads: 2
