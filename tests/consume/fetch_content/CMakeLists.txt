cmake_minimum_required(VERSION 3.16)
project(agrimot_fetch_content_consumer LANGUAGES CXX)

include(FetchContent)
FetchContent_Declare(agrimot SOURCE_DIR "${AGRIMOT_SOURCE_DIR}")
FetchContent_MakeAvailable(agrimot)

if(TARGET agrimot_catch_main OR TARGET minimal_tracking)
  message(FATAL_ERROR "agrimot built its tests or examples as a subproject")
endif()

enable_testing()
add_executable(consumer "${AGRIMOT_CONSUMER_MAIN}")
target_link_libraries(consumer PRIVATE agrimot::agrimot agrimot::io)
target_compile_definitions(consumer PRIVATE AGRIMOT_CONSUMER_USES_IO)
add_test(NAME consumer COMMAND consumer)
