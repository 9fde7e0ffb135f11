# Goal-distance reward (simplified UDIL, XIRL-style) and GWIL (Gromov-Wasserstein imitation).
udil_add_test(NAME baselines_tests SOURCES goal_distance_test.cpp gromov_wasserstein_test.cpp)
target_include_directories(baselines_tests PRIVATE ${PROJECT_SOURCE_DIR}/examples)
udil_add_test(NAME baselines_gwil_tests SOURCES gwil_test.cpp)
target_include_directories(baselines_gwil_tests PRIVATE ${PROJECT_SOURCE_DIR}/examples)
udil_add_compile_fail_test(NAME baselines_goal_distance_needs_environment
  SOURCE goal_distance_non_environment.cpp
  REGEX "udil::Environment: the type must have `Observation reset")
