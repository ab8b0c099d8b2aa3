agrimot_add_test(agrimot_io_pcd_tests
  SOURCES lzf_test.cpp pcd_header_test.cpp pcd_read_test.cpp pcd_write_test.cpp pcd_real_test.cpp
  LIBS agrimot::io)
