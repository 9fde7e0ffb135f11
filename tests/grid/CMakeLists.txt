# The experiment grid's scripts (scripts/grid/): the wall time its runs record, and the walker table.
add_test(NAME grid_wall_time
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/wall_time_test.sh ${PROJECT_SOURCE_DIR}
                 ${CMAKE_BINARY_DIR})

# The walker table's grid (manifest.sh's table figure) and its printer, scripts/walker_table.py,
# which reads the bodies' demonstrations with numpy (UDIL_NUMPY_PYTHON: tests/io/CMakeLists.txt).
if(UDIL_NUMPY_PYTHON)
  add_test(NAME grid_walker_table
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/walker_table_test.sh ${PROJECT_SOURCE_DIR}
                   ${UDIL_NUMPY_PYTHON})
endif()
