# agrimot-sim: the simulated greenhouse written as a dataset folder.
add_executable(agrimot-sim agrimot_sim.cpp)
target_link_libraries(agrimot-sim PRIVATE agrimot::io agrimot::sim CLI11::CLI11 agrimot_warnings)
# Rendering is compute-bound: optimised in Debug builds too (see examples/experiment).
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(agrimot-sim PRIVATE $<$<CONFIG:Debug>:-O2>)
endif()
