target: fig4
quality: paper
seconds: 16.409429292
threads: 2
