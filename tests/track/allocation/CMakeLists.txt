# The steady-state allocation count, in a project of its own: it replaces the global operator new,
# and it is built with g++ at -O2 without sanitizers, whatever the enclosing build's compiler and
# flags. With clang++ 14 the count is not yet zero: 4 allocations in 100 frames at 300 fruit under
# `paper` with GatePolicy::forbid (docs/performance.md, the goals table), an open finding.
# AGRIMOT_INCLUDE_DIR and AGRIMOT_CATCH_MAIN name the library's headers and Catch2's runner.
cmake_minimum_required(VERSION 3.16)
project(agrimot_allocation_count LANGUAGES CXX)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Catch2 2.13...<3 REQUIRED)

add_executable(allocation_count allocation_test.cpp "${AGRIMOT_CATCH_MAIN}")
target_compile_features(allocation_count PRIVATE cxx_std_17)
target_include_directories(allocation_count PRIVATE "${AGRIMOT_INCLUDE_DIR}"
                                                   "${CMAKE_CURRENT_SOURCE_DIR}/..")
target_link_libraries(allocation_count PRIVATE Eigen3::Eigen Catch2::Catch2)
