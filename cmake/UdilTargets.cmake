# Helpers for udil's own tests, examples and benchmarks.

# udil_add_test(NAME name SOURCES a.cpp ... [LIBS lib ...] [LABELS l ...] [TIMEOUT s])
# A GoogleTest executable registered as one CTest test.
find_package(GTest REQUIRED)
function(udil_add_test)
  cmake_parse_arguments(T "" "NAME;TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE udil::udil udil_dev_options GTest::gtest_main ${T_LIBS})
  add_test(NAME ${T_NAME} COMMAND ${T_NAME} WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  set_tests_properties(${T_NAME} PROPERTIES TIMEOUT ${T_TIMEOUT} LABELS "${T_LABELS}")
endfunction()

# udil_add_compile_fail_test(NAME name SOURCE file.cpp REGEX "expected diagnostic" [LIBS ...])
# Passes when SOURCE fails to compile AND the compiler's output matches REGEX, so a test cannot
# pass by failing for an unrelated reason.
function(udil_add_compile_fail_test)
  cmake_parse_arguments(T "" "NAME;SOURCE;REGEX" "LIBS" ${ARGN})
  add_library(${T_NAME} OBJECT EXCLUDE_FROM_ALL ${T_SOURCE})
  target_link_libraries(${T_NAME} PRIVATE udil::udil ${T_LIBS})
  add_test(NAME ${T_NAME}
           COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target ${T_NAME})
  set_tests_properties(${T_NAME} PROPERTIES PASS_REGULAR_EXPRESSION "${T_REGEX}" LABELS compile-fail)
endfunction()

# udil_add_subdirectories(a b c): add each listed subdirectory that has a CMakeLists.txt.
macro(udil_add_subdirectories)
  foreach(dir ${ARGN})
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
      add_subdirectory(${dir})
    endif()
  endforeach()
endmacro()
