# agrimot::opencv — cv::Mat in and out of agrimot's clouds, masks and depth images, and a sphere
# fit through cv::solve. Needs OpenCV's core and imgcodecs (Debian: libopencv-dev).
if(NOT TARGET opencv_core OR NOT TARGET opencv_imgcodecs)
  find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)
endif()

agrimot_component_target(opencv)
target_link_libraries(agrimot_opencv INTERFACE agrimot opencv_core opencv_imgcodecs)
