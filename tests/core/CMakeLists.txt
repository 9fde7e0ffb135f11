udil_add_test(NAME core_tests SOURCES random_test.cpp environment_test.cpp)
udil_add_compile_fail_test(NAME core_not_an_environment SOURCE not_an_environment.cpp
  REGEX "udil::Environment: the type must have `udil::Step<Observation> step")
