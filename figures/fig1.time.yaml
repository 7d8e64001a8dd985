target: fig1
quality: paper
seconds: 23.289612822
threads: 2
