# What the example programs share (examples/common): command-line options.
udil_add_test(NAME common_options_test SOURCES options_test.cpp LIBS udil_examples_common)
