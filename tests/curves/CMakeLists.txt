# Learning curves over seeds (examples/curves) and the shaded bands of the shared plot.
udil_add_test(NAME curves_tests
  SOURCES learning_curves_test.cpp plot_band_test.cpp
  LIBS udil_examples_common
  TIMEOUT 60)

if(UDIL_BUILD_EXAMPLES)
  # udil-curves end to end on the runs in data/: the PNG, the markdown table, the mismatch warning
  # and a parse error that names file, line and column.
  add_test(NAME curves_program_smoke
           COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:udil-curves>
                   -DDATA=${CMAKE_CURRENT_SOURCE_DIR}/data
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/smoke
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_udil_curves.cmake)
  set_tests_properties(curves_program_smoke PROPERTIES TIMEOUT 60)
endif()

# The code block of docs/curves.md, compiled and run so the documentation cannot rot.
file(READ ${PROJECT_SOURCE_DIR}/docs/curves.md curves_doc)
string(REGEX MATCH "```cpp\n(.*)\n```\n\n\\(This block" curves_doc_block "${curves_doc}")
string(REGEX REPLACE "^```cpp\n" "" curves_doc_code "${curves_doc_block}")
string(REGEX REPLACE "\n```\n\n\\(This block$" "\n" curves_doc_code "${curves_doc_code}")
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/curves_docs_example.cpp CONTENT "${curves_doc_code}" @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/docs/curves.md)
add_executable(curves_docs_example ${CMAKE_CURRENT_BINARY_DIR}/curves_docs_example.cpp)
target_link_libraries(curves_docs_example PRIVATE udil::udil udil_dev_options)
target_include_directories(curves_docs_example PRIVATE ${PROJECT_SOURCE_DIR}/examples)
add_test(NAME curves_docs_example COMMAND curves_docs_example)
set_tests_properties(curves_docs_example PROPERTIES PASS_REGULAR_EXPRESSION
  "10000 steps: 0\\.390 \\+- 0\\.090 over 2 runs\n.*\n\\| goal \\| 2 \\| 10000 \\| 0\\.390 \\+- 0\\.090 \\| 0\\.480 / 0\\.300 \\|\n")
