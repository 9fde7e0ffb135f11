# The toy environments are headers (include "toy/..."); udil-toy-cross-domain runs UDIL on the
# cross-domain point mass with the settings that decide whether g is learned.
add_executable(udil-toy-cross-domain udil_toy_cross_domain.cpp)
target_link_libraries(udil-toy-cross-domain PRIVATE udil_examples_common)
if(UDIL_BUILD_TESTS)
  add_test(NAME toy_cross_domain_smoke COMMAND udil-toy-cross-domain --steps 1500 --oracle --frozen)
  set_tests_properties(toy_cross_domain_smoke PROPERTIES
    PASS_REGULAR_EXPRESSION "steps +1500  score [0-9.]+ \\+- [0-9.]+\n.*g weights\n +0 +0 +2 +0\n *-0.5 +0 +0 +0\n")
endif()
