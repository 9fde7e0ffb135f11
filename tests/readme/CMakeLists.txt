# The README's usage example is compiled and run, so it never rots: the first ```cpp block.
file(READ ${PROJECT_SOURCE_DIR}/README.md readme)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/README.md)
string(FIND "${readme}" "```cpp\n" start)
if(start EQUAL -1)
  message(FATAL_ERROR "README.md has no ```cpp usage block")
endif()
math(EXPR start "${start} + 7")
string(SUBSTRING "${readme}" ${start} -1 rest)
string(FIND "${rest}" "```" stop)
string(SUBSTRING "${rest}" 0 ${stop} usage)
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/readme_usage.cpp CONTENT "${usage}" @ONLY)
add_executable(readme_usage ${CMAKE_CURRENT_BINARY_DIR}/readme_usage.cpp)
target_link_libraries(readme_usage PRIVATE udil::udil udil_dev_options)
add_test(NAME readme_usage COMMAND readme_usage examples/sweep/data/gripper_demos.npz
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
# The Gripper demonstrations' task-relevant dimensions are the 9 describing the blocks.
set_tests_properties(readme_usage PROPERTIES
  PASS_REGULAR_EXPRESSION "kept 9 of 17 dimensions: 2 3 4 5 6 7 13 14 15")
