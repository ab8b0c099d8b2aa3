# agrimot-sim: the simulated greenhouse written as a dataset folder.
add_executable(agrimot-sim agrimot_sim.cpp)
target_link_libraries(agrimot-sim PRIVATE agrimot::io agrimot::sim CLI11::CLI11 agrimot_warnings)
# Rendering is compute-bound: optimised in Debug builds too (see examples/experiment).
agrimot_optimize_in_debug(agrimot-sim)
