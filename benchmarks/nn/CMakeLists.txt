# MLP training-step benchmark; run side by side with mlp_pytorch.py through run_comparison.sh.
add_executable(nn_mlp_benchmark mlp_benchmark.cpp)
target_link_libraries(nn_mlp_benchmark PRIVATE udil::udil udil_dev_options udil_blas benchmark::benchmark)
# The same program compiled for this machine's instruction set (AVX2/FMA/AVX-512 where present):
# Eigen picks its SIMD kernels at compile time, OpenBLAS and PyTorch pick theirs at run time.
add_executable(nn_mlp_benchmark_native mlp_benchmark.cpp)
target_link_libraries(nn_mlp_benchmark_native PRIVATE udil::udil udil_dev_options udil_blas benchmark::benchmark)
# GCC 12 warns about its own AVX-512 intrinsics headers under -Wextra; silence that noise only.
target_compile_options(nn_mlp_benchmark_native PRIVATE -march=native -Wno-maybe-uninitialized)

# The Mlp's products, udil's against Eigen's expression (docs/benchmarks-rl.md); native for the
# tiled AVX-512 kernel, which a portable build does not compile.
foreach(target nn_products_benchmark nn_products_benchmark_native)
  add_executable(${target} products_benchmark.cpp)
  target_link_libraries(${target} PRIVATE udil::udil udil_dev_options benchmark::benchmark)
endforeach()
target_compile_options(nn_products_benchmark_native PRIVATE -march=native -Wno-maybe-uninitialized -Wno-uninitialized)
