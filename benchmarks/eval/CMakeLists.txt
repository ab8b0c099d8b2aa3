# Evaluation speed: 1,000 frames x 50 objects, parsing included, in at most 1 s.
if(NOT TARGET agrimot::io)
  message(STATUS "agrimot: eval benchmark skipped (it reads MOTChallenge files: needs agrimot::io)")
  return()
endif()
find_package(benchmark REQUIRED)
add_executable(agrimot_eval_benchmark eval_benchmark.cpp)
target_link_libraries(agrimot_eval_benchmark PRIVATE agrimot::io benchmark::benchmark agrimot_warnings)
