udil_add_test(NAME nn_tests SOURCES mlp_test.cpp adam_test.cpp serialization_test.cpp)
# Its own executable: it redefines eigen_assert, which must not mix with other translation units.
udil_add_test(NAME nn_no_alloc_test SOURCES no_alloc_test.cpp)
