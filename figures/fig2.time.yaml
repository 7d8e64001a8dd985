target: fig2
quality: paper
seconds: 18.012491232
threads: 2
