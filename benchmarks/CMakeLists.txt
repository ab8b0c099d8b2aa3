# Micro-benchmarks (Google Benchmark); build them with the `bench` preset.
find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
  message(FATAL_ERROR "agrimot: benchmarks need Google Benchmark; install it: apt-get install libbenchmark-dev")
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin")

add_subdirectory(assign)
add_subdirectory(eval)
add_subdirectory(perception)
if(TARGET agrimot::sim)
  add_subdirectory(sim)
endif()
add_subdirectory(track)
