find_package(Threads REQUIRED)
agrimot_add_test(agrimot_sim_tests
  SOURCES renderer_test.cpp camera_path_test.cpp sequence_test.cpp random_test.cpp
  LIBS agrimot::sim Threads::Threads OPTIMIZED)

# The renderer against the plain one (tests/sim/reference_renderer.hpp), which tests every
# primitive on every pixel: tens of millions of ray tests a frame, optimised in every build type
# and not instrumented by the sanitizers (minutes under them; the renderer runs instrumented in
# agrimot_sim_tests).
agrimot_add_test(agrimot_sim_render_tests SOURCES renderer_reference_test.cpp
  LIBS agrimot::sim OPTIMIZED UNINSTRUMENTED)

# Lifting simulated frames (sphere fits over thousands of points; all 700 frames of the default
# greenhouse for the detector calibration) takes seconds when optimised and many minutes at -O0,
# so these tests are optimised in every build type; and they are not instrumented by the
# sanitizers (minutes even at -O1), which run the renderer, the detector and the lift on fewer
# frames in agrimot_sim_tests, agrimot_perception_tests and agrimot_experiment_tests.
agrimot_add_test(agrimot_sim_lift_tests SOURCES oracle_lift_test.cpp calibration_test.cpp
  LIBS agrimot::sim Threads::Threads OPTIMIZED UNINSTRUMENTED COST 60)
