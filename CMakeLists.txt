cmake_minimum_required(VERSION 3.16...3.25)

# The version lives in one place: include/agrimot/version.hpp.
file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/include/agrimot/version.hpp" agrimot_version_lines
     REGEX "#define AGRIMOT_VERSION_(MAJOR|MINOR|PATCH) ")
foreach(part MAJOR MINOR PATCH)
  string(REGEX REPLACE ".*#define AGRIMOT_VERSION_${part} ([0-9]+).*" "\\1" agrimot_version_${part}
                       "${agrimot_version_lines}")
endforeach()

project(agrimot
  VERSION ${agrimot_version_MAJOR}.${agrimot_version_MINOR}.${agrimot_version_PATCH}
  DESCRIPTION "3D multi-object tracking world models for agro-food robots"
  HOMEPAGE_URL "https://github.com/agrimot/agrimot"
  LANGUAGES CXX)

if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(AGRIMOT_TOP_LEVEL ON)
else()
  set(AGRIMOT_TOP_LEVEL OFF)
endif()

option(AGRIMOT_BUILD_TESTS "Build the tests" ${AGRIMOT_TOP_LEVEL})
option(AGRIMOT_BUILD_EXAMPLES "Build the examples and command-line tools" ${AGRIMOT_TOP_LEVEL})
option(AGRIMOT_BUILD_BENCHMARKS "Build the benchmarks (needs libbenchmark-dev)" OFF)
option(AGRIMOT_INSTALL "Generate the install target" ${AGRIMOT_TOP_LEVEL})
option(AGRIMOT_WARNINGS_AS_ERRORS "Build the project's own code with -Werror" ${AGRIMOT_TOP_LEVEL})

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(AgrimotDependencies)
include(AgrimotTargets)
include(AgrimotPython)

# The examples come first: the tests of the tools and of the experiment driver use their targets.
if(AGRIMOT_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(AGRIMOT_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(AGRIMOT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(AGRIMOT_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
if(AGRIMOT_INSTALL)
  include(AgrimotInstall)
endif()

include(AgrimotSummary)
