# agrimot::sim — the simulated greenhouse: plants, the camera path, depth rendering with L515-like
# noise, calibrated and oracle detectors. Needs the core alone.
agrimot_component_target(sim)
target_link_libraries(agrimot_sim INTERFACE agrimot)
