find_package(Catch2 2.13...<3 QUIET)
if(NOT Catch2_FOUND)
  message(FATAL_ERROR "agrimot: tests need Catch2 2.x; install it: apt-get install catch2 (or -DAGRIMOT_BUILD_TESTS=OFF)")
endif()
include(Catch)

option(AGRIMOT_PRECOMPILE_HEADERS "Precompile Catch2 and Eigen for the tests (off for clang-tidy)" ON)
set(AGRIMOT_TEST_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data")

# What every test translation unit is compiled with.
add_library(agrimot_test_options INTERFACE)
target_link_libraries(agrimot_test_options INTERFACE Catch2::Catch2 agrimot::agrimot agrimot_warnings)
target_compile_definitions(agrimot_test_options INTERFACE
  AGRIMOT_TEST_DATA_DIR="${AGRIMOT_TEST_DATA_DIR}")

# Catch2's test runner, compiled once (without the precompiled header, which would hide
# CATCH_CONFIG_MAIN from catch.hpp).
add_library(agrimot_catch_main OBJECT catch_main.cpp)
target_link_libraries(agrimot_catch_main PUBLIC agrimot_test_options)
# Catch2's runner is not under test: compiled without sanitizer instrumentation, which more than
# doubles the time of this largest of the test units (the tests themselves stay instrumented).
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(agrimot_catch_main PRIVATE -fno-sanitize=all)
endif()

# Catch2 and Eigen dominate compile time: precompiled once, in an otherwise empty target, for the
# test executables built at -O0 (those optimised in Debug builds precompile their own, since a
# precompiled header holds the optimisation level).
if(AGRIMOT_PRECOMPILE_HEADERS)
  file(CONFIGURE OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/test_pch.cpp"
       CONTENT "// Holds the tests' precompiled header.\n")
  add_library(agrimot_test_pch OBJECT "${CMAKE_CURRENT_BINARY_DIR}/test_pch.cpp")
  target_link_libraries(agrimot_test_pch PRIVATE agrimot_test_options)
  target_precompile_headers(agrimot_test_pch PRIVATE <catch2/catch.hpp> <Eigen/Dense>)
endif()

# agrimot_add_test(<name> SOURCES <files...> [LIBS <targets...>] [OPTIMIZED])
# One Catch2 executable whose test cases ctest discovers one by one. OPTIMIZED: compute-bound
# tests (whole frames rendered and fitted), see agrimot_optimize_in_debug.
function(agrimot_add_test name)
  cmake_parse_arguments(arg "OPTIMIZED" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${arg_SOURCES})
  target_link_libraries(${name} PRIVATE agrimot_catch_main agrimot_test_options ${arg_LIBS})
  # The headers are instantiated once per executable, not once per source file.
  set_target_properties(${name} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
  if(arg_OPTIMIZED)
    agrimot_optimize_in_debug(${name})
    if(AGRIMOT_PRECOMPILE_HEADERS)
      target_precompile_headers(${name} PRIVATE <catch2/catch.hpp> <Eigen/Dense>)
    endif()
  elseif(AGRIMOT_PRECOMPILE_HEADERS)
    target_precompile_headers(${name} REUSE_FROM agrimot_test_pch)
  endif()
  catch_discover_tests(${name} TEST_PREFIX "${name}: ")
endfunction()

foreach(layer core filter assign track perception eval dataset adapters layout)
  add_subdirectory(${layer})
endforeach()
add_subdirectory(headers)
option(AGRIMOT_BUILD_DOCS_TESTS "Compile and run every C++ block of README.md and docs/*.md" ON)
if(AGRIMOT_BUILD_DOCS_TESTS)
  add_subdirectory(docs)
endif()
if(TARGET agrimot::io)
  add_subdirectory(io)
endif()
if(TARGET agrimot::sim)
  add_subdirectory(sim)
endif()
# The experiment driver is application code, built with the examples.
if(TARGET agrimot_experiment_driver)
  add_subdirectory(experiment)
endif()
option(AGRIMOT_BUILD_CONSUMER_TESTS "Build small projects against the package (install, FetchContent, add_subdirectory)" ON)
if(AGRIMOT_BUILD_CONSUMER_TESTS)
  add_subdirectory(consume)
endif()
