# Benchmarks and reports
