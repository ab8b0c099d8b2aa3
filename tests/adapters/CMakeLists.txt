# Adapter tests: each adapter's own, and the real recordings through several adapters together.
if(TARGET agrimot::l515)
  agrimot_add_test(agrimot_l515_tests
    SOURCES l515_deproject_test.cpp l515_intrinsics_json_test.cpp
    LIBS agrimot::l515)
endif()

if(TARGET agrimot::abb)
  agrimot_add_test(agrimot_abb_tests
    SOURCES abb_robtarget_test.cpp abb_pose_log_test.cpp
    LIBS agrimot::abb)
endif()

if(TARGET agrimot::opencv)
  agrimot_add_test(agrimot_opencv_tests
    SOURCES opencv_mat_test.cpp opencv_sphere_fit_test.cpp
    LIBS agrimot::opencv)
endif()

if(TARGET agrimot::opencv AND TARGET agrimot::l515 AND TARGET agrimot::abb AND TARGET agrimot::io)
  agrimot_add_test(agrimot_adapters_real_data_tests
    SOURCES real_data_test.cpp
    LIBS agrimot::opencv agrimot::l515 agrimot::abb agrimot::io
    OPTIMIZED)
endif()
