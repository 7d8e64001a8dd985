target: fig4
quality: paper
seconds: 13.1698779
threads: 2
