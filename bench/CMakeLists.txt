# Benchmarks are scripts (bench/*.sh); nothing to build here.
