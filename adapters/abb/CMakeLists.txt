# agrimot::abb — poses from ABB robot controllers: RAPID robtarget text, CSV flange pose logs,
# and the eye-in-hand composition into the camera pose. Needs Eigen alone.
add_library(agrimot_abb INTERFACE)
add_library(agrimot::abb ALIAS agrimot_abb)
set_target_properties(agrimot_abb PROPERTIES EXPORT_NAME abb)
target_include_directories(agrimot_abb INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_compile_features(agrimot_abb INTERFACE cxx_std_17)
target_link_libraries(agrimot_abb INTERFACE agrimot)
