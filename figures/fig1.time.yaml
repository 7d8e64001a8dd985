target: fig1
quality: paper
seconds: 8.378445895
threads: 2
