find_package(Catch2 2.13...<3 QUIET)
if(NOT Catch2_FOUND)
  message(FATAL_ERROR "agrimot: tests need Catch2 2.x; install it: apt-get install catch2 (or -DAGRIMOT_BUILD_TESTS=OFF)")
endif()
include(Catch)

add_library(agrimot_catch_main OBJECT catch_main.cpp)
target_link_libraries(agrimot_catch_main PUBLIC Catch2::Catch2)

option(AGRIMOT_PRECOMPILE_HEADERS "Precompile Catch2 and Eigen for the tests (off for clang-tidy)" ON)
set(AGRIMOT_TEST_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data")

# agrimot_add_test(<name> SOURCES <files...> [LIBS <targets...>])
# One Catch2 executable whose test cases ctest discovers one by one.
function(agrimot_add_test name)
  cmake_parse_arguments(arg "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${arg_SOURCES} $<TARGET_OBJECTS:agrimot_catch_main>)
  target_link_libraries(${name} PRIVATE Catch2::Catch2 agrimot::agrimot ${arg_LIBS} agrimot_warnings)
  target_compile_definitions(${name} PRIVATE AGRIMOT_TEST_DATA_DIR="${AGRIMOT_TEST_DATA_DIR}")
  # Catch2 and Eigen dominate compile time; parse them once per test executable.
  if(AGRIMOT_PRECOMPILE_HEADERS)
    target_precompile_headers(${name} PRIVATE <catch2/catch.hpp> <Eigen/Dense>)
  endif()
  catch_discover_tests(${name} TEST_PREFIX "${name}: ")
endfunction()

foreach(layer core filter assign track perception eval adapters docs)
  add_subdirectory(${layer})
endforeach()
if(TARGET agrimot::io)
  add_subdirectory(io)
endif()
add_subdirectory(consume)
