udil_add_test(NAME stats_tests SOURCES mi_estimator_test.cpp elbow_test.cpp TIMEOUT 120)
udil_add_compile_fail_test(NAME stats_mi_estimator_int_scalar SOURCE mi_estimator_int_scalar.cpp
  REGEX "udil::MIEstimator<Scalar>: Scalar must be float or double")
