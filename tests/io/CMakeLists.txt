# io/: .npy, .npz and demonstrations files, settings records.
udil_add_test(NAME io_tests SOURCES npy_test.cpp npz_test.cpp demonstrations_test.cpp numpy_files_test.cpp
                               settings_record_test.cpp)

# numpy itself (Debian python3-numpy): a fresh set of numpy-written files for io_tests to read, and
# a check with np.load of the files io_tests writes. The first python3 that imports numpy is used.
if(NOT DEFINED UDIL_NUMPY_PYTHON)
  set(numpy_python "")
  foreach(candidate ${Python3_EXECUTABLE} /usr/bin/python3 python3)
    find_program(udil_python_candidate NAMES ${candidate} NO_CACHE)
    if(udil_python_candidate AND NOT numpy_python)
      execute_process(COMMAND ${udil_python_candidate} -c "import numpy"
                      RESULT_VARIABLE numpy_rc OUTPUT_QUIET ERROR_QUIET)
      if(numpy_rc EQUAL 0)
        set(numpy_python ${udil_python_candidate})
      endif()
    endif()
    unset(udil_python_candidate)
  endforeach()
  set(UDIL_NUMPY_PYTHON "${numpy_python}" CACHE FILEPATH "A python3 with numpy, for the io interoperability tests")
endif()
if(UDIL_NUMPY_PYTHON)
  set(fresh ${CMAKE_CURRENT_BINARY_DIR}/numpy_written)
  set(ours ${CMAKE_CURRENT_BINARY_DIR}/udil_written)
  file(MAKE_DIRECTORY ${ours})
  add_test(NAME io_numpy_writes COMMAND ${UDIL_NUMPY_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/numpy_files.py write ${fresh})
  add_test(NAME io_reads_numpy_files COMMAND io_tests --gtest_filter=NumpyFiles.*
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  add_test(NAME io_writes_for_numpy COMMAND io_tests --gtest_filter=NumpyInterop.*
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  add_test(NAME io_numpy_reads_udil_files COMMAND ${UDIL_NUMPY_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/numpy_files.py check ${ours})
  set_tests_properties(io_numpy_writes PROPERTIES FIXTURES_SETUP io_numpy_files)
  set_tests_properties(io_reads_numpy_files PROPERTIES FIXTURES_REQUIRED io_numpy_files ENVIRONMENT UDIL_NUMPY_DIR=${fresh})
  set_tests_properties(io_writes_for_numpy PROPERTIES FIXTURES_SETUP io_udil_files ENVIRONMENT UDIL_NUMPY_OUT=${ours})
  set_tests_properties(io_numpy_reads_udil_files PROPERTIES FIXTURES_REQUIRED io_udil_files)
else()
  message(STATUS "udil: no python3 with numpy; the io tests read only the committed numpy files")
endif()

# The libFuzzer target, built with clang in a sub-build at test time (not part of the main build).
find_program(UDIL_CLANGXX NAMES clang++ clang++-14)
if(UDIL_CLANGXX)
  add_test(NAME io_fuzz
           COMMAND ${CMAKE_COMMAND} -DCLANGXX=${UDIL_CLANGXX} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/fuzz
                   -DINCLUDE_DIR=${PROJECT_SOURCE_DIR}/include -DSEEDS=${CMAKE_CURRENT_SOURCE_DIR}/data
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/fuzz -DGENERATOR=${CMAKE_GENERATOR}
                   -DRUNS=150000 -DMAX_SECONDS=30
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.cmake)
  # Labelled long: the fuzzer brings its own sanitizers, so the sanitizer CI pass skips it.
  set_tests_properties(io_fuzz PROPERTIES LABELS "fuzz;long" TIMEOUT 600)
else()
  message(STATUS "udil: clang++ not found; the io fuzz test is not registered")
endif()

# Load/save speed (Google Benchmark); built only on request: cmake --build <dir> --target io_load_benchmark
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(io_load_benchmark EXCLUDE_FROM_ALL load_benchmark.cpp)
  target_link_libraries(io_load_benchmark PRIVATE udil::udil udil_dev_options benchmark::benchmark)
endif()
