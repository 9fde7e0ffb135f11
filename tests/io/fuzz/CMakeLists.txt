# Stand-alone build of the libFuzzer target, configured with clang by ../run_fuzz.cmake (the main
# build may use any compiler; libFuzzer needs clang).
cmake_minimum_required(VERSION 3.21)
project(udil_io_fuzz LANGUAGES CXX)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(ZLIB REQUIRED)
add_executable(fuzz_demonstrations fuzz_demonstrations.cpp)
target_compile_features(fuzz_demonstrations PRIVATE cxx_std_20)
target_include_directories(fuzz_demonstrations PRIVATE ${UDIL_INCLUDE_DIR})
target_link_libraries(fuzz_demonstrations PRIVATE Eigen3::Eigen ZLIB::ZLIB)
set(sanitizers -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)
target_compile_options(fuzz_demonstrations PRIVATE ${sanitizers} -g -O1 -fno-omit-frame-pointer)
target_link_options(fuzz_demonstrations PRIVATE ${sanitizers})
