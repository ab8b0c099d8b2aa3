# Concurrent readers of one tracker under ThreadSanitizer: a project of its own, so that it is
# built with -fsanitize=thread whatever the enclosing build's flags (AddressSanitizer cannot be
# combined with it). AGRIMOT_INCLUDE_DIR names the library's headers.
cmake_minimum_required(VERSION 3.16)
project(agrimot_concurrent_readers LANGUAGES CXX)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)

add_executable(concurrent_readers concurrent_readers.cpp)
target_compile_features(concurrent_readers PRIVATE cxx_std_17)
target_include_directories(concurrent_readers PRIVATE "${AGRIMOT_INCLUDE_DIR}")
target_link_libraries(concurrent_readers PRIVATE Eigen3::Eigen Threads::Threads)
target_compile_options(concurrent_readers PRIVATE -fsanitize=thread -O1 -g)
target_link_options(concurrent_readers PRIVATE -fsanitize=thread)
