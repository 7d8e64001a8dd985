target: validation
quality: paper
seconds: 14.153360278
threads: 2
