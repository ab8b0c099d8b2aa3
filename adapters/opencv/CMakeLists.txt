# agrimot::opencv — cv::Mat in and out of agrimot's clouds, masks and depth images, and a sphere
# fit through cv::solve. Needs OpenCV's core and imgcodecs (Debian: libopencv-dev).
if(NOT TARGET opencv_core OR NOT TARGET opencv_imgcodecs)
  find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)
endif()

add_library(agrimot_opencv INTERFACE)
add_library(agrimot::opencv ALIAS agrimot_opencv)
set_target_properties(agrimot_opencv PROPERTIES EXPORT_NAME opencv)
target_include_directories(agrimot_opencv INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_compile_features(agrimot_opencv INTERFACE cxx_std_17)
target_link_libraries(agrimot_opencv INTERFACE agrimot opencv_core opencv_imgcodecs)
