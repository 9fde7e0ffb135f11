# TD3 / DAC update throughput, side by side with PyTorch (run_td3_update.sh; see docs/benchmarks-rl.md).
find_package(CLI11 CONFIG REQUIRED)
add_executable(td3_update td3_update.cpp)
target_link_libraries(td3_update PRIVATE udil::udil udil_dev_options udil_blas CLI11::CLI11)
# The same program for this machine's instruction set (AVX2/FMA/AVX-512): Eigen picks its SIMD
# kernels at compile time, while OpenBLAS and PyTorch pick theirs at run time.
add_executable(td3_update_native td3_update.cpp)
target_link_libraries(td3_update_native PRIVATE udil::udil udil_dev_options udil_blas CLI11::CLI11)
# GCC 12 warns about its own AVX-512 intrinsics headers under -Wextra; silence that noise only.
target_compile_options(td3_update_native PRIVATE -march=native -Wno-maybe-uninitialized)
