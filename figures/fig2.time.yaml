target: fig2
quality: paper
seconds: 19.263007075
threads: 2
