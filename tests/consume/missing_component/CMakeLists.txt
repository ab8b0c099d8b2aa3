cmake_minimum_required(VERSION 3.16)
project(agrimot_missing_component_consumer LANGUAGES NONE)

find_package(agrimot 0.1 CONFIG REQUIRED COMPONENTS io nonexistent)
