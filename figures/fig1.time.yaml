target: fig1
quality: paper
seconds: 8.721792939
threads: 2
