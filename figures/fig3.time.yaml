target: fig3
quality: paper
seconds: 4.271801273
threads: 2
