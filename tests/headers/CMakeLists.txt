# Every public header compiles on its own: for each header of include/ and of each enabled
# component's include root (adapters/<name>/include/), a generated translation unit that holds
# only `#include <agrimot/...>`, compiled with that component's target (its include directories
# and dependencies) and the project's warnings. A header that misses an include, or leans on one
# included before it, fails the build with an error in
# <build>/tests/headers/<component>/<header>.cpp, which names the header.
#
# Why object libraries built with the rest, and not ctest tests running `-fsyntax-only`: measured
# with g++ 12 on the 2-core CI machine, the 113 headers take 190 s of CPU at `-fsyntax-only` and
# 208 s at `-c -O0 -g0` (the front end is nearly all of either), so what decides is what runs
# again: ninja recompiles only the units whose headers changed, while a test would compile all 113
# on every ctest run. Their build takes 213 s of CPU, about 110 s of wall time with both cores, in
# a clean build. The units are compiled at -O0 without debug information or sanitizer
# instrumentation whatever the build type,
# since nothing of theirs is kept; a build that adds nothing here (the sanitizer build) can turn
# them off.
option(AGRIMOT_BUILD_HEADER_TESTS "Compile every public header on its own (about 200 s of CPU)" ON)
if(NOT AGRIMOT_BUILD_HEADER_TESTS)
  return()
endif()

# agrimot_header_check(<name> <target> <include-root>): the object library
# agrimot_header_check_<name>, one unit per header under <include-root>/agrimot/.
function(agrimot_header_check name target include_root)
  file(GLOB_RECURSE headers CONFIGURE_DEPENDS RELATIVE "${include_root}"
       "${include_root}/agrimot/*.hpp")
  set(sources "")
  foreach(header IN LISTS headers)
    set(source "${CMAKE_CURRENT_BINARY_DIR}/${name}/${header}.cpp")
    file(CONFIGURE OUTPUT "${source}" CONTENT "#include <${header}>\n")
    list(APPEND sources "${source}")
  endforeach()
  add_library(agrimot_header_check_${name} OBJECT ${sources})
  target_link_libraries(agrimot_header_check_${name} PRIVATE ${target} agrimot_warnings)
  set_target_properties(agrimot_header_check_${name} PROPERTIES UNITY_BUILD OFF)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(agrimot_header_check_${name} PRIVATE -O0 -g0 -fno-sanitize=all)
  endif()
endfunction()

agrimot_header_check(agrimot agrimot::agrimot "${PROJECT_SOURCE_DIR}/include")
foreach(component IN LISTS AGRIMOT_COMPONENTS)
  agrimot_header_check(${component} agrimot::${component}
                       "${PROJECT_SOURCE_DIR}/adapters/${component}/include")
endforeach()
