# agrimot::l515 — the Intel RealSense camera model without librealsense: intrinsics from JSON
# (nlohmann_json) or rs2_intrinsics, deprojection as the SDK computes it, depth images as clouds.
if(NOT TARGET nlohmann_json::nlohmann_json)
  find_package(nlohmann_json 3.10 REQUIRED)
endif()

add_library(agrimot_l515 INTERFACE)
add_library(agrimot::l515 ALIAS agrimot_l515)
set_target_properties(agrimot_l515 PROPERTIES EXPORT_NAME l515)
target_include_directories(agrimot_l515 INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_compile_features(agrimot_l515 INTERFACE cxx_std_17)
target_link_libraries(agrimot_l515 INTERFACE agrimot nlohmann_json::nlohmann_json)
