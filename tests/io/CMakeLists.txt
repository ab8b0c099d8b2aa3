agrimot_add_test(agrimot_io_pcd_tests
  SOURCES lzf_test.cpp pcd_header_test.cpp pcd_read_test.cpp pcd_write_test.cpp pcd_real_test.cpp
  LIBS agrimot::io OPTIMIZED)

agrimot_add_test(agrimot_io_dataset_tests
  SOURCES dataset_round_trip_test.cpp dataset_errors_test.cpp dataset_schema_test.cpp
          mask_rle_test.cpp ply_test.cpp reader_limits_test.cpp
  LIBS agrimot::io)
target_compile_definitions(agrimot_io_dataset_tests
  PRIVATE AGRIMOT_SCHEMA_DIR="${PROJECT_SOURCE_DIR}/docs/schema")

# Tracker state files, checked over a simulated plant (agrimot::sim's greenhouse and camera path).
# Here, unoptimised, it adds 12.5 s of CPU to the unit's compile and 22 s of test cases (9 s the
# longest); in agrimot_io_pcd_tests, optimised, it added 57 s of CPU to compile.
if(TARGET agrimot::sim)
  target_sources(agrimot_io_dataset_tests PRIVATE tracker_state_test.cpp)
  target_link_libraries(agrimot_io_dataset_tests PRIVATE agrimot::sim)
endif()
