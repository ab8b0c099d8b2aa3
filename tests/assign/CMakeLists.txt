agrimot_add_test(agrimot_assign_tests
  SOURCES solve_assignment_test.cpp brute_force_test.cpp components_test.cpp numerics_test.cpp
  OPTIMIZED)
