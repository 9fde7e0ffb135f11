# The MI estimator against scikit-learn: a C++ timing program driven by bench_mi_sklearn.py,
# which runs both on the same data in one run (see docs/benchmarks-stats.md).
add_executable(udil-bench-mi bench_mi.cpp)
target_link_libraries(udil-bench-mi PRIVATE udil::udil udil_dev_options)
