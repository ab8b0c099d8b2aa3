# The library's targets. Every target is INTERFACE (header-only) and is reached through the same
# agrimot::<name> ALIAS in-tree, through FetchContent / add_subdirectory, and once installed.

include(GNUInstallDirs)

# agrimot_interface_target(<target> <export-name> <include-root> <install-include-dir>): an
# INTERFACE target reached as agrimot::<export-name>, its headers under <include-root> in the build
# tree and under <install-include-dir> (relative to the prefix) once installed. Every component has
# an include root of its own, so a program that links agrimot::agrimot alone cannot reach the
# headers of io, sim or an adapter, in the build tree or installed.
function(agrimot_interface_target target export_name include_root install_include_dir)
  add_library(${target} INTERFACE)
  add_library(agrimot::${export_name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${export_name})
  target_include_directories(${target} INTERFACE
    $<BUILD_INTERFACE:${include_root}>
    $<INSTALL_INTERFACE:${install_include_dir}>)
  target_compile_features(${target} INTERFACE cxx_std_17)
endfunction()

# agrimot_component_target(<name>): the target of the component in adapters/<name>/, whose headers
# are adapters/<name>/include/agrimot/<name>/ and install under include/agrimot-<name>/.
function(agrimot_component_target name)
  agrimot_interface_target(agrimot_${name} ${name} "${CMAKE_CURRENT_SOURCE_DIR}/include"
                           "${CMAKE_INSTALL_INCLUDEDIR}/agrimot-${name}")
endfunction()

agrimot_interface_target(agrimot agrimot "${PROJECT_SOURCE_DIR}/include" "${CMAKE_INSTALL_INCLUDEDIR}")
target_link_libraries(agrimot INTERFACE Eigen3::Eigen)

# The components, each in adapters/<name>/ with its CMakeLists.txt.
set(AGRIMOT_COMPONENTS "")
foreach(component io sim opencv l515 abb)
  string(TOUPPER ${component} upper)
  if(AGRIMOT_WITH_${upper})
    add_subdirectory(adapters/${component})
    list(APPEND AGRIMOT_COMPONENTS ${component})
  endif()
endforeach()

# Warning flags for the project's own translation units (tests, examples, benchmarks); never
# exported, so consumers keep their own flags.
# Clang's -Wconversion includes -Wsign-conversion, which GCC's leaves out in C++: the project's own
# code gets the same set from both. (The library's headers are held to -Wsign-conversion too, by
# tests/warnings/, as users may compile them.)
add_library(agrimot_warnings INTERFACE)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(agrimot_warnings INTERFACE
    -Wall -Wextra -Wpedantic -Wconversion -Wshadow
    $<$<CXX_COMPILER_ID:Clang>:-Wno-sign-conversion>
    $<$<BOOL:${AGRIMOT_WARNINGS_AS_ERRORS}>:-Werror>)
elseif(MSVC)
  target_compile_options(agrimot_warnings INTERFACE
    /W4 /permissive- $<$<BOOL:${AGRIMOT_WARNINGS_AS_ERRORS}>:/WX>)
endif()

# agrimot_optimize_in_debug(<target> [UNINSTRUMENTED]): for the project's compute-bound executables
# (rendering and sphere fits over whole frames), which would take minutes at -O0. Debug builds
# compile them with AGRIMOT_DEBUG_OPTIMIZE_FLAGS: -O2 and line tables only by default; the `dev`
# preset, whose build is instrumented with AddressSanitizer and UndefinedBehaviorSanitizer, uses
# -O1, which compiles several times faster under instrumentation. UNINSTRUMENTED: compiled at -O2
# without the sanitizers' instrumentation, for executables whose code paths other tests run
# instrumented and which would take minutes even at -O1 under it (the full detector calibration,
# the tools run by their command-line tests).
set(AGRIMOT_DEBUG_OPTIMIZE_FLAGS "-O2;-g1" CACHE STRING
    "Compile options of the optimised-in-Debug executables (GCC and Clang)")
function(agrimot_optimize_in_debug target)
  cmake_parse_arguments(arg "UNINSTRUMENTED" "" "" ${ARGN})
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    set(flags ${AGRIMOT_DEBUG_OPTIMIZE_FLAGS})
    if(arg_UNINSTRUMENTED)
      list(APPEND flags -O2 -fno-sanitize=all)
    endif()
    target_compile_options(${target} PRIVATE "$<$<CONFIG:Debug>:${flags}>")
  endif()
endfunction()
