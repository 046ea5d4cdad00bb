# integration tests: end-to-end runs of the omnisteer tool
