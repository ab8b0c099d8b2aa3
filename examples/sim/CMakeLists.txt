# agrimot-sim: the simulated greenhouse written as a dataset folder.
add_executable(agrimot-sim agrimot_sim.cpp)
target_link_libraries(agrimot-sim PRIVATE agrimot::io agrimot::sim CLI11::CLI11 agrimot_warnings)
# Rendering is compute-bound: optimised in Debug builds too, and, like agrimot-experiment, not
# instrumented by the sanitizers (the renderer and the dataset writer run instrumented in
# agrimot_sim_tests and agrimot_io_dataset_tests; instrumented, this unit compiles twice as slowly).
agrimot_optimize_in_debug(agrimot-sim UNINSTRUMENTED)
