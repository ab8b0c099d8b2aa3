find_package(Threads REQUIRED)
agrimot_add_test(agrimot_sim_tests
  SOURCES renderer_test.cpp camera_path_test.cpp sequence_test.cpp random_test.cpp
  LIBS agrimot::sim Threads::Threads)

# Lifting simulated frames (sphere fits over thousands of points, 140 frames for the detector
# calibration) takes seconds when optimised and minutes at -O0, so these tests are optimised in
# every build type.
agrimot_add_test(agrimot_sim_lift_tests SOURCES oracle_lift_test.cpp calibration_test.cpp
  LIBS agrimot::sim)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(agrimot_sim_lift_tests PRIVATE -O2)
endif()
