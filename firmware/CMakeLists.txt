# firmware: see README.md
