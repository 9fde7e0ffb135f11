# The toy environments and the paper's appendix example on time invariance.
udil_add_test(NAME toy_tests SOURCES toy_environments_test.cpp time_invariance_test.cpp)
target_include_directories(toy_tests PRIVATE ${PROJECT_SOURCE_DIR}/examples)
