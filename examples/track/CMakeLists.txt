add_executable(agrimot-track agrimot_track.cpp)
target_link_libraries(agrimot-track PRIVATE agrimot::io CLI11::CLI11 agrimot_warnings)
