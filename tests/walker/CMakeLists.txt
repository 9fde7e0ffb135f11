find_package(box2d CONFIG REQUIRED)
udil_add_test(NAME walker_tests
  SOURCES physics_test.cpp observation_test.cpp determinism_test.cpp training_test.cpp
  LIBS box2d::box2d
  TIMEOUT 120)
target_include_directories(walker_tests PRIVATE ${PROJECT_SOURCE_DIR}/examples)

# End-to-end: a short TD3 run on the cheetah (a few seconds in Release, far longer under sanitizers).
udil_add_test(NAME walker_td3_tests
  SOURCES td3_learning_test.cpp
  LIBS box2d::box2d
  LABELS long
  TIMEOUT 600)
target_include_directories(walker_td3_tests PRIVATE ${PROJECT_SOURCE_DIR}/examples)

udil_add_test(NAME walker_render_tests
  SOURCES render_test.cpp
  LIBS box2d::box2d udil_examples_common
  TIMEOUT 60)
target_include_directories(walker_render_tests PRIVATE ${PROJECT_SOURCE_DIR}/examples)

# The shipped experts and demonstrations in examples/walker/data.
udil_add_test(NAME walker_data_tests
  SOURCES shipped_data_test.cpp
  LIBS box2d::box2d
  TIMEOUT 120)
target_include_directories(walker_data_tests PRIVATE ${PROJECT_SOURCE_DIR}/examples)
target_compile_definitions(walker_data_tests PRIVATE UDIL_WALKER_DATA="${PROJECT_SOURCE_DIR}/examples/walker/data")
