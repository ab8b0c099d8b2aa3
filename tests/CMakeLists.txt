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

# Catch2 and Eigen dominate the parsing of a test unit: precompiled once for the test executables
# built at -O0, and once for those optimised in Debug builds (OPTIMIZED, and instrumented; a
# precompiled header holds the optimisation level and the sanitizer flags, so they cannot share
# one), each in an otherwise empty target.
if(AGRIMOT_PRECOMPILE_HEADERS)
  file(CONFIGURE OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/test_pch.cpp"
       CONTENT "// Holds the tests' precompiled header.\n")
  add_library(agrimot_test_pch OBJECT "${CMAKE_CURRENT_BINARY_DIR}/test_pch.cpp")
  add_library(agrimot_test_pch_optimized OBJECT "${CMAKE_CURRENT_BINARY_DIR}/test_pch.cpp")
  agrimot_optimize_in_debug(agrimot_test_pch_optimized)
  foreach(pch agrimot_test_pch agrimot_test_pch_optimized)
    target_link_libraries(${pch} PRIVATE agrimot_test_options)
    target_precompile_headers(${pch} PRIVATE <catch2/catch.hpp> <Eigen/Dense>)
  endforeach()
endif()

# agrimot_add_test(<name> SOURCES <files...> [LIBS <targets...>] [OPTIMIZED [UNINSTRUMENTED]]
#                  [COST <seconds>])
# One Catch2 executable whose test cases ctest discovers one by one. OPTIMIZED: compute-bound
# tests (whole frames rendered and fitted), see agrimot_optimize_in_debug, which also says what
# UNINSTRUMENTED means.
# COST: a guess of the seconds its slowest case takes, for ctest to start such cases first in a
# build that has no timings of its own yet (so that the run does not end on one of them alone).
function(agrimot_add_test name)
  cmake_parse_arguments(arg "OPTIMIZED;UNINSTRUMENTED" "COST" "SOURCES;LIBS" ${ARGN})
  if(arg_UNINSTRUMENTED AND NOT arg_OPTIMIZED)
    message(FATAL_ERROR "agrimot_add_test(${name}): UNINSTRUMENTED is a kind of OPTIMIZED")
  endif()
  add_executable(${name} ${arg_SOURCES})
  target_link_libraries(${name} PRIVATE agrimot_catch_main agrimot_test_options ${arg_LIBS})
  # The headers are instantiated once per executable, not once per source file.
  set_target_properties(${name} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
  if(arg_UNINSTRUMENTED)
    agrimot_optimize_in_debug(${name} UNINSTRUMENTED)
  elseif(arg_OPTIMIZED)
    agrimot_optimize_in_debug(${name})
    if(AGRIMOT_PRECOMPILE_HEADERS)
      target_precompile_headers(${name} REUSE_FROM agrimot_test_pch_optimized)
    endif()
  elseif(AGRIMOT_PRECOMPILE_HEADERS)
    target_precompile_headers(${name} REUSE_FROM agrimot_test_pch)
  endif()
  set(properties "")
  if(arg_COST)
    set(properties PROPERTIES COST ${arg_COST})
  endif()
  catch_discover_tests(${name} TEST_PREFIX "${name}: " ${properties})
endfunction()

# The folders whose units take longest to compile come first: ninja starts ready units in the
# order the build files list them, and a clean build should not end on one of them alone.
# The experiment driver is application code, built with the examples.
if(TARGET agrimot_experiment_driver)
  add_subdirectory(experiment)
  add_subdirectory(tools)
endif()
foreach(layer perception track)
  add_subdirectory(${layer})
endforeach()
if(TARGET agrimot::sim)
  add_subdirectory(sim)
endif()
foreach(layer core filter assign eval dataset adapters layout)
  add_subdirectory(${layer})
endforeach()
if(TARGET agrimot::io)
  add_subdirectory(io)
endif()
add_subdirectory(headers)
if(TARGET agrimot_python)
  add_subdirectory(python)
endif()
option(AGRIMOT_BUILD_FUZZERS "Build the readers' libFuzzer targets and run each briefly (Clang)" ON)
if(AGRIMOT_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
option(AGRIMOT_BUILD_DOCS_TESTS "Compile and run every C++ block of README.md and docs/*.md" ON)
if(AGRIMOT_BUILD_DOCS_TESTS)
  add_subdirectory(docs)
endif()

# A user's program that includes every public header, at strict warnings as errors: with GCC in
# C++17, built optimised with NDEBUG as a release build (the optimiser's warnings, asserts compiled
# out) and run, and in C++20 checked with -fsyntax-only; with Clang in C++17, checked with
# -fsyntax-only and by clang-tidy on the same headers: tests/warnings/. (Clang in C++20 as well
# would repeat GCC's C++20 pass and Clang's C++17 one, for a tenth of the tests' time.)
option(AGRIMOT_BUILD_WARNINGS_TESTS
  "Build every public header with GCC and Clang at strict warnings, and run clang-tidy on them" ON)
set(all_components io sim opencv l515 abb)
if(AGRIMOT_BUILD_WARNINGS_TESTS AND NOT AGRIMOT_COMPONENTS STREQUAL all_components)
  message(STATUS "agrimot: warnings tests skipped: they include every component's headers, and "
                 "not every component is on")
elseif(AGRIMOT_BUILD_WARNINGS_TESTS)
  find_program(AGRIMOT_GXX NAMES g++)
  find_program(AGRIMOT_CLANGXX NAMES clang++ clang++-14)
  find_program(AGRIMOT_CLANG_TIDY NAMES clang-tidy clang-tidy-14)
  foreach(tool AGRIMOT_GXX:g++ AGRIMOT_CLANGXX:clang AGRIMOT_CLANG_TIDY:clang-tidy)
    string(REPLACE ":" ";" tool "${tool}")
    list(GET tool 0 variable)
    list(GET tool 1 package)
    if(NOT ${variable})
      message(FATAL_ERROR "agrimot: the warnings tests need ${package}; install it: apt-get install "
                          "${package} (or -DAGRIMOT_BUILD_WARNINGS_TESTS=OFF)")
    endif()
  endforeach()
  # agrimot_warnings_test(<name> <compiler> <-D options...>): builds tests/warnings/ with
  # <compiler>, and runs its program where -DAGRIMOT_RUN_STANDARD=<standard> asks for one.
  function(agrimot_warnings_test name compiler)
    set(test_command "")
    if(ARGN MATCHES "-DAGRIMOT_RUN_STANDARD=")
      set(test_command --test-command ${CMAKE_CTEST_COMMAND} --output-on-failure)
    endif()
    add_test(NAME warnings.${name}
      COMMAND ${CMAKE_CTEST_COMMAND}
        --build-and-test "${CMAKE_CURRENT_SOURCE_DIR}/warnings" "${CMAKE_CURRENT_BINARY_DIR}/warnings/${name}"
        --build-generator "${CMAKE_GENERATOR}"
        --build-run-dir "${CMAKE_CURRENT_BINARY_DIR}/warnings/${name}"
        --build-options "-DCMAKE_CXX_COMPILER=${compiler}" "-DAGRIMOT_SOURCE_DIR=${PROJECT_SOURCE_DIR}" ${ARGN}
        ${test_command})
  endfunction()
  agrimot_warnings_test(gcc "${AGRIMOT_GXX}" -DCMAKE_BUILD_TYPE=Release -DAGRIMOT_RUN_STANDARD=17)
  agrimot_warnings_test(clang_tidy "${AGRIMOT_CLANGXX}" -DAGRIMOT_CXX_STANDARDS=17
                        "-DAGRIMOT_CLANG_TIDY=${AGRIMOT_CLANG_TIDY}")
  # Among the longest tests: started first (see COST above).
  set_tests_properties(warnings.gcc warnings.clang_tidy PROPERTIES COST 100)
endif()

option(AGRIMOT_BUILD_CONSUMER_TESTS "Build small projects against the package (install, FetchContent, add_subdirectory)" ON)
if(AGRIMOT_BUILD_CONSUMER_TESTS)
  add_subdirectory(consume)
endif()
