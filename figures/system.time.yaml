target: system
quality: paper
seconds: 0.926039779
threads: 2
