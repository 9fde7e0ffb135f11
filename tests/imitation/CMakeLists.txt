udil_add_test(NAME imitation_tests SOURCES affine_encoder_test.cpp decorrelation_test.cpp discriminator_test.cpp guide_example_test.cpp)
udil_add_compile_fail_test(NAME imitation_mismatched_sizes SOURCE mismatched_sizes.cpp
  REGEX "the AffineEncoder's output size Dim must equal the Discriminator's embedding size")
