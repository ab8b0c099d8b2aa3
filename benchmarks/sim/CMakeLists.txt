# Simulation speed: rendering a frame of the default greenhouse, its noisy cloud and a whole
# simulated frame (docs/performance.md).
add_executable(agrimot_sim_bench sim_bench.cpp)
target_link_libraries(agrimot_sim_bench PRIVATE agrimot::sim benchmark::benchmark agrimot_warnings)
