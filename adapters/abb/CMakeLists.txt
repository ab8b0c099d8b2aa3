# agrimot::abb — poses from ABB robot controllers: RAPID robtarget text, CSV flange pose logs,
# and the eye-in-hand composition into the camera pose. Needs Eigen alone.
agrimot_interface_target(agrimot_abb abb "${CMAKE_CURRENT_SOURCE_DIR}/include")
target_link_libraries(agrimot_abb INTERFACE agrimot)
