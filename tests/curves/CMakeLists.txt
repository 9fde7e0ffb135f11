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
