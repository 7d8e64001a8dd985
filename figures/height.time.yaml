target: height
quality: paper
seconds: 114.485140062
threads: 2
