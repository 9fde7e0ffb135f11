find_package(box2d CONFIG REQUIRED)
udil_add_test(NAME walker_tests
  SOURCES physics_test.cpp observation_test.cpp determinism_test.cpp
  LIBS box2d::box2d
  TIMEOUT 120)
target_include_directories(walker_tests PRIVATE ${PROJECT_SOURCE_DIR}/examples)
