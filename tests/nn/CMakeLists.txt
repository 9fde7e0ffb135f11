udil_add_test(NAME nn_tests SOURCES mlp_test.cpp adam_test.cpp serialization_test.cpp)
# Its own executable: it redefines eigen_assert, which must not mix with other translation units.
udil_add_test(NAME nn_no_alloc_test SOURCES no_alloc_test.cpp)

# The Mlp's products, and the no-allocation check, again with the tiled AVX-512 kernel compiled in
# (the default build is portable), where this machine can run it.
udil_add_test(NAME nn_products_test SOURCES products_test.cpp)
include(CheckCXXSourceRuns)
set(CMAKE_REQUIRED_FLAGS "-mavx512f -mfma")
check_cxx_source_runs("int main() { return __builtin_cpu_supports(\"avx512f\") ? 0 : 1; }" UDIL_HOST_HAS_AVX512)
unset(CMAKE_REQUIRED_FLAGS)
if(UDIL_HOST_HAS_AVX512)
  udil_add_test(NAME nn_products_avx512_test SOURCES products_test.cpp)
  udil_add_test(NAME nn_no_alloc_avx512_test SOURCES no_alloc_test.cpp)
  foreach(target nn_products_avx512_test nn_no_alloc_avx512_test)
    # GCC 12 flags its own AVX-512 intrinsics (`__m512 __Y = __Y;`) inside Eigen's packet math.
    target_compile_options(${target} PRIVATE -mavx512f -mfma -Wno-maybe-uninitialized -Wno-uninitialized)
    target_compile_definitions(${target} PRIVATE UDIL_EXPECT_TILED_PRODUCTS)
  endforeach()
endif()
