agrimot_add_test(agrimot_perception_tests
  SOURCES
    coco_rle_test.cpp
    lift_test.cpp
    mask_test.cpp
    roi_test.cpp
    sensor_model_test.cpp
    sphere_fit_test.cpp)
