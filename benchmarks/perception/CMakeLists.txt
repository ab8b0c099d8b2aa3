# Perception speed: lift per frame (simulated greenhouse, real 4K depth image) and sphere fits on
# synthetic caps, beside PCL's SACSegmentation when PCL is installed (docs/performance.md).
# PCL is a peer to measure against, never a dependency of the library or its tests.
add_executable(agrimot_perception_bench lift_bench.cpp sphere_fit_bench.cpp)
target_link_libraries(agrimot_perception_bench
  PRIVATE agrimot::agrimot agrimot::sim benchmark::benchmark agrimot_warnings)

if(TARGET agrimot::opencv AND TARGET agrimot::l515)
  target_compile_definitions(agrimot_perception_bench PRIVATE
    AGRIMOT_BENCH_REAL_DEPTH="${PROJECT_SOURCE_DIR}/tests/data/real/wur_tomato_depth")
  target_link_libraries(agrimot_perception_bench PRIVATE agrimot::opencv agrimot::l515)
endif()

# PCL's headers and the three libraries SACSegmentation needs, found directly: PCLConfig.cmake
# would also look for VTK (through features and 2d), which on Debian needs MPI and a C compiler.
find_path(AGRIMOT_PCL_INCLUDE_DIR pcl/segmentation/sac_segmentation.h
  PATH_SUFFIXES pcl-1.14 pcl-1.13 pcl-1.12 pcl-1.11 pcl-1.10)
find_library(AGRIMOT_PCL_SEGMENTATION pcl_segmentation)
find_library(AGRIMOT_PCL_SAMPLE_CONSENSUS pcl_sample_consensus)
find_library(AGRIMOT_PCL_COMMON pcl_common)
if(AGRIMOT_PCL_INCLUDE_DIR AND AGRIMOT_PCL_SEGMENTATION AND AGRIMOT_PCL_SAMPLE_CONSENSUS
   AND AGRIMOT_PCL_COMMON)
  target_sources(agrimot_perception_bench PRIVATE pcl_sphere_bench.cpp)
  target_include_directories(agrimot_perception_bench SYSTEM PRIVATE ${AGRIMOT_PCL_INCLUDE_DIR})
  target_link_libraries(agrimot_perception_bench PRIVATE
    ${AGRIMOT_PCL_SEGMENTATION} ${AGRIMOT_PCL_SAMPLE_CONSENSUS} ${AGRIMOT_PCL_COMMON})
else()
  message(STATUS "agrimot: PCL not found, agrimot_perception_bench without the PCL cases (apt-get install libpcl-dev)")
endif()

# Full-precision fits and lifted detections, to compare two builds (compare_fit_dumps.py).
add_executable(agrimot_fit_dump fit_dump.cpp)
target_link_libraries(agrimot_fit_dump PRIVATE agrimot::agrimot agrimot::sim agrimot_warnings)
