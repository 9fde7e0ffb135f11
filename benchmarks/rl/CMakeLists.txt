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

# End-to-end training throughput of the example learners (run_end_to_end.sh; see
# docs/benchmarks-rl.md). Built from the examples' own setup code, so only with the examples.
if(TARGET udil_walker AND TARGET udil_sweep)
  foreach(target end_to_end end_to_end_native)
    add_executable(${target} end_to_end.cpp)
    target_link_libraries(${target} PRIVATE udil_walker udil_sweep udil_dev_options udil_blas
                          CLI11::CLI11)
    target_compile_definitions(${target} PRIVATE
      UDIL_WALKER_DATA_DIR="${PROJECT_SOURCE_DIR}/examples/walker/data"
      UDIL_SWEEP_DATA_DIR="${PROJECT_SOURCE_DIR}/examples/sweep/data")
  endforeach()
  # As td3_update_native: this machine's instruction set for Eigen's kernels.
  target_compile_options(end_to_end_native PRIVATE -march=native -Wno-maybe-uninitialized)
endif()
