# Sweep arena: env steps per second per core (docs/benchmarks-sweep.md).
add_executable(sweep_benchmark sweep_benchmark.cpp)
target_link_libraries(sweep_benchmark PRIVATE udil_sweep udil_dev_options benchmark::benchmark)
