cmake_minimum_required(VERSION 3.16)
project(agrimot_find_package_consumer LANGUAGES CXX)

find_package(agrimot 0.1 CONFIG REQUIRED COMPONENTS io)

add_executable(consumer "${AGRIMOT_CONSUMER_MAIN}")
target_link_libraries(consumer PRIVATE agrimot::agrimot agrimot::io)
target_compile_definitions(consumer PRIVATE AGRIMOT_CONSUMER_USES_IO)
