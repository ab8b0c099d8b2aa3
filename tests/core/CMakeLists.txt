agrimot_add_test(agrimot_core_tests
  SOURCES chi2_test.cpp rigid_transform_test.cpp small_cholesky_test.cpp symmetrize_test.cpp
          validation_test.cpp)
