# CI hooks of the tools/ scripts.
