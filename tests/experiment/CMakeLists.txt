# The paper's experiment: its pieces, the pipeline end to end on the simulated greenhouse, and the
# agrimot-experiment / agrimot-sim tools.
agrimot_add_test(agrimot_experiment_tests
  SOURCES
    fruit_matching_test.cpp
    voxel_cloud_test.cpp
    oracle_run_test.cpp
    noisy_run_test.cpp
  LIBS agrimot_experiment_driver
  OPTIMIZED COST 60)

if(TARGET agrimot-experiment)
  agrimot_add_test(agrimot_experiment_cli_tests SOURCES agrimot_experiment_cli_test.cpp
    LIBS agrimot::io)
  target_compile_definitions(agrimot_experiment_cli_tests PRIVATE
    AGRIMOT_EXPERIMENT_EXE="$<TARGET_FILE:agrimot-experiment>"
    AGRIMOT_SIM_EXE="$<TARGET_FILE:agrimot-sim>")
  add_dependencies(agrimot_experiment_cli_tests agrimot-experiment agrimot-sim)
endif()
# The end-to-end cases render and fit whole frames: optimised in Debug builds too, so that they
# take seconds rather than many minutes.
