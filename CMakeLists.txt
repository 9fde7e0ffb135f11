cmake_minimum_required(VERSION 3.21)
project(udil VERSION 0.1.0
        DESCRIPTION "Unsupervised cross-domain imitation learning with task-relevant embeddings"
        LANGUAGES CXX)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# The library: headers only. Eigen for everything; zlib for compressed .npz members (io/ only).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(ZLIB REQUIRED)

add_library(udil INTERFACE)
add_library(udil::udil ALIAS udil)
target_compile_features(udil INTERFACE cxx_std_20)
target_include_directories(udil INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(udil INTERFACE Eigen3::Eigen ZLIB::ZLIB)

install(TARGETS udil EXPORT udilTargets)
install(DIRECTORY include/udil DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT udilTargets NAMESPACE udil:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/udil)
configure_package_config_file(cmake/udilConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/udilConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/udil)
# Header-only: the version file must not reject consumers built for another pointer size.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/udilConfigVersion.cmake
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/udilConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/udilConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/udil)

if(NOT PROJECT_IS_TOP_LEVEL)
  return()
endif()

# ---- Everything below is for developing udil itself, never inherited by consumers. ----
option(UDIL_BUILD_TESTS "Build the tests" ON)
option(UDIL_BUILD_EXAMPLES "Build the example programs and environments" ON)
option(UDIL_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(UDIL_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(UDIL_WARNINGS_AS_ERRORS "Fail the build on any warning in udil's own code (CI)" OFF)
# Measured (docs/benchmarks-nn.md): with portable flags OpenBLAS is faster at 64- and 256-wide
# layers; with -march=native Eigen's own kernels are faster at both and OpenBLAS should be off.
option(UDIL_USE_OPENBLAS "Route Eigen's matrix products in examples and benchmarks to OpenBLAS" ON)
option(UDIL_NATIVE_ARCH "Compile examples and benchmarks for this CPU (-march=native); results then differ in the last bits from portable builds" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Warnings and sanitizers for udil's own targets only (udil_dev_options).
add_library(udil_dev_options INTERFACE)
target_compile_options(udil_dev_options INTERFACE -Wall -Wextra -Wpedantic)
if(UDIL_WARNINGS_AS_ERRORS)
  target_compile_options(udil_dev_options INTERFACE -Werror)
endif()
if(UDIL_SANITIZE)
  target_compile_options(udil_dev_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                                    -fno-sanitize-recover=undefined)
  target_link_options(udil_dev_options INTERFACE -fsanitize=address,undefined)
endif()

# The linear-algebra backend of examples and benchmarks (never of the library target).
add_library(udil_blas INTERFACE)
if(UDIL_USE_OPENBLAS)
  # The single-threaded build (Debian's libopenblas-serial-dev), found before the system default:
  # RL-sized products gain nothing from a second thread, and on a busy machine the pthread build's
  # spinning workers made a 3,000-step sweep run 60x slower (docs/benchmarks-rl.md). Parallelism
  # comes from running seeds side by side. CMake puts the library's folder in the build RPATH, so
  # the programs load this variant whatever the system's alternative points to.
  find_library(UDIL_OPENBLAS_LIBRARY NAMES openblas
               HINTS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/openblas-serial REQUIRED)
  target_compile_definitions(udil_blas INTERFACE EIGEN_USE_BLAS)
  target_link_libraries(udil_blas INTERFACE ${UDIL_OPENBLAS_LIBRARY})
  if(UDIL_OPENBLAS_LIBRARY MATCHES "openblas-serial")
    message(STATUS "udil: matrix products in examples and benchmarks use single-threaded OpenBLAS (${UDIL_OPENBLAS_LIBRARY})")
  else()
    message(WARNING "udil: no single-threaded OpenBLAS found, using ${UDIL_OPENBLAS_LIBRARY}; "
                    "run the programs with OPENBLAS_NUM_THREADS=1, or install libopenblas-serial-dev")
  endif()
else()
  message(STATUS "udil: matrix products in examples and benchmarks use Eigen's own kernels")
endif()
if(UDIL_NATIVE_ARCH)
  # GCC 12's AVX-512 intrinsics headers trip its own -Wmaybe-uninitialized (`__m512 __Y = __Y;`).
  target_compile_options(udil_blas INTERFACE -march=native -Wno-maybe-uninitialized)
  message(STATUS "udil: examples and benchmarks are compiled for this CPU (-march=native)")
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(UdilTargets)

if(UDIL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(UDIL_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(UDIL_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
