target: fig3
quality: paper
seconds: 7.473272738
threads: 2
