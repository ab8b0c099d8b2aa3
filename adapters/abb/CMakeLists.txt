# agrimot::abb — poses from ABB robot controllers: RAPID robtarget text, CSV flange pose logs,
# and the eye-in-hand composition into the camera pose. Needs Eigen alone.
agrimot_component_target(abb)
target_link_libraries(agrimot_abb INTERFACE agrimot)
