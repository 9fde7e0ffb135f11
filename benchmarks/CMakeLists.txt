# Benchmarks: Google Benchmark programs and side-by-side comparisons against peers.
# Never run by CTest; see docs/benchmarks.md for the commands and the results.
find_package(benchmark REQUIRED)
udil_add_subdirectories(stats nn rl sweep walker baselines)
