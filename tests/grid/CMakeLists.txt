# The experiment grid's scripts on this machine (scripts/grid/): the wall time its runs record.
add_test(NAME grid_wall_time
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/wall_time_test.sh ${PROJECT_SOURCE_DIR}
                 ${CMAKE_BINARY_DIR})
