# Benchmarks report figures (docs/performance.md); bench-smoke tests only check they run.
find_package(benchmark REQUIRED)
