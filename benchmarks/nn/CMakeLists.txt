# MLP training-step benchmark; run side by side with mlp_pytorch.py through run_comparison.sh.
add_executable(nn_mlp_benchmark mlp_benchmark.cpp)
target_link_libraries(nn_mlp_benchmark PRIVATE udil::udil udil_dev_options udil_blas benchmark::benchmark)
# The same program compiled for this machine's instruction set (AVX2/FMA/AVX-512 where present):
# Eigen picks its SIMD kernels at compile time, OpenBLAS and PyTorch pick theirs at run time.
add_executable(nn_mlp_benchmark_native mlp_benchmark.cpp)
target_link_libraries(nn_mlp_benchmark_native PRIVATE udil::udil udil_dev_options udil_blas benchmark::benchmark)
# GCC 12 warns about its own AVX-512 intrinsics headers under -Wextra; silence that noise only.
target_compile_options(nn_mlp_benchmark_native PRIVATE -march=native -Wno-maybe-uninitialized)
