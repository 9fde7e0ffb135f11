# Tests mirror include/udil/ and examples/. Each folder registers its own tests.
udil_add_subdirectories(core stats embedding io nn imitation rl baselines toy common sweep walker curves readme grid slurm)

# Every public header compiles on its own: one generated translation unit per header.
file(GLOB_RECURSE udil_public_headers CONFIGURE_DEPENDS
     RELATIVE ${PROJECT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}/include/udil/*.hpp)
set(udil_header_units "")
foreach(header ${udil_public_headers})
  string(MAKE_C_IDENTIFIER ${header} unit)
  set(unit_file ${CMAKE_CURRENT_BINARY_DIR}/header_units/${unit}.cpp)
  file(CONFIGURE OUTPUT ${unit_file} CONTENT "#include <${header}>\n#include <${header}>  // include guard\n")
  list(APPEND udil_header_units ${unit_file})
endforeach()
add_library(udil_header_units OBJECT ${udil_header_units})
target_link_libraries(udil_header_units PRIVATE udil::udil udil_dev_options)
add_test(NAME headers_compile_alone
         COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target udil_header_units)

# Consumers: the installed package through find_package, and add_subdirectory.
add_test(NAME consumer_install
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer_install
                 -DGENERATOR=${CMAKE_GENERATOR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/consumers/run_install_consumer.cmake)
add_test(NAME consumer_subdirectory
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer_subdirectory
                 -DGENERATOR=${CMAKE_GENERATOR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/consumers/run_subdirectory_consumer.cmake)
set_tests_properties(consumer_install consumer_subdirectory PROPERTIES LABELS consumer TIMEOUT 600)
