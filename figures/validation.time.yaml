target: validation
quality: paper
seconds: 17.176362826
threads: 2
