cmake_minimum_required(VERSION 3.16)
project(agrimot_find_package_consumer LANGUAGES CXX)

find_package(agrimot 0.1 CONFIG REQUIRED COMPONENTS io sim)

enable_testing()
add_executable(consumer "${AGRIMOT_CONSUMER_MAIN}")
target_link_libraries(consumer PRIVATE agrimot::agrimot agrimot::io)
target_compile_definitions(consumer PRIVATE AGRIMOT_CONSUMER_USES_IO)
add_test(NAME consumer COMMAND consumer)

include("${CMAKE_CURRENT_LIST_DIR}/../isolation.cmake")
