cmake_minimum_required(VERSION 3.16)
project(agrimot_add_subdirectory_consumer LANGUAGES CXX)

add_subdirectory("${AGRIMOT_SOURCE_DIR}" agrimot)

if(TARGET agrimot_catch_main OR TARGET minimal_tracking)
  message(FATAL_ERROR "agrimot built its tests or examples as a subproject")
endif()

enable_testing()
add_executable(consumer "${AGRIMOT_CONSUMER_MAIN}")
target_link_libraries(consumer PRIVATE agrimot::agrimot)
add_test(NAME consumer COMMAND consumer)

include("${CMAKE_CURRENT_LIST_DIR}/../isolation.cmake")
