agrimot_add_test(agrimot_filter_tests
  SOURCES constant_position_test.cpp constant_velocity_test.cpp kalman_test.cpp)

# The 10^6-step stability test is an executable of its own, built with optimization in every build
# type: at -O0 Eigen's fixed-size arithmetic is ~100 times slower and the test would take minutes.
# (In one executable with the other filter tests, the linker may keep their -O0 copies of the
# shared template code.) Not instrumented by the sanitizers, which run the same predict and update
# code in agrimot_filter_tests: under them its unit compiles and runs several times slower.
# The update's property test on badly scaled covariances (6,000 cases) shares it: about 5 s at -O0
# under the sanitizers, half a second here.
agrimot_add_test(agrimot_filter_stability_tests
  SOURCES kalman_property_test.cpp kalman_stability_test.cpp
  OPTIMIZED UNINSTRUMENTED)
