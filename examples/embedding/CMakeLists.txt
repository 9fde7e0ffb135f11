# udil-embedding: the task-relevant embedding of a demonstrations file (MI table, elbow, curve).
add_executable(udil-embedding main.cpp)
target_link_libraries(udil-embedding PRIVATE udil_examples_common)

if(UDIL_BUILD_TESTS)
  # Run on the built-in synthetic demonstrations (which it also saves), then read that file back.
  set(out ${CMAKE_CURRENT_BINARY_DIR}/smoke)
  add_test(NAME embedding_example_synthetic
           COMMAND udil-embedding --save-demos ${out}/synthetic.npz --csv ${out}/curve.csv --png ${out}/curve.png)
  add_test(NAME embedding_example_from_file
           COMMAND udil-embedding ${out}/synthetic.npz --csv ${out}/curve2.csv --png ${out}/curve2.png)
  file(MAKE_DIRECTORY ${out})
  set_tests_properties(embedding_example_synthetic PROPERTIES FIXTURES_SETUP embedding_demos
                       PASS_REGULAR_EXPRESSION "selected dimensions \\(3\\): 2 7 11\n")
  set_tests_properties(embedding_example_from_file PROPERTIES FIXTURES_REQUIRED embedding_demos
                       PASS_REGULAR_EXPRESSION "selected dimensions \\(3\\): 2 7 11\n")
endif()
