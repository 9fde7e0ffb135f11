# Tests of the sweep arena (examples/sweep) and the shared rendering helpers (examples/common).
udil_add_test(NAME sweep_render_test SOURCES render_test.cpp LIBS udil_examples_common)
udil_add_test(NAME sweep_environment_test SOURCES environment_test.cpp LIBS udil_sweep)
udil_add_test(NAME sweep_demonstrations_test SOURCES demonstrations_test.cpp LIBS udil_sweep)
target_compile_definitions(sweep_demonstrations_test PRIVATE
                           UDIL_SWEEP_DATA_DIR="${PROJECT_SOURCE_DIR}/examples/sweep/data")
