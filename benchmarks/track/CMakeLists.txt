# Tracker speed: cost-matrix construction and Tracker3d::step on one plant and along a row of up
# to 100,000 tracks (docs/performance.md).
add_executable(agrimot_track_bench track_bench.cpp)
target_link_libraries(agrimot_track_bench PRIVATE agrimot::agrimot benchmark::benchmark agrimot_warnings)
