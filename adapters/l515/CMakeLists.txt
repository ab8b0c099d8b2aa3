# agrimot::l515 — the Intel RealSense camera model without librealsense: intrinsics from JSON
# (nlohmann_json) or rs2_intrinsics, deprojection as the SDK computes it, depth images as clouds.
if(NOT TARGET nlohmann_json::nlohmann_json)
  find_package(nlohmann_json 3.10 REQUIRED)
endif()

agrimot_component_target(l515)
target_link_libraries(agrimot_l515 INTERFACE agrimot nlohmann_json::nlohmann_json)
