# Every public header compiles on its own: for each header of include/ and of each enabled
# component's include root (adapters/<name>/include/), a generated translation unit that holds
# only `#include <agrimot/...>`, compiled with that component's target (its include directories
# and dependencies) and the project's warnings. A header that misses an include, or leans on one
# included before it, fails the build with an error in
# <build>/tests/headers/<component>/<header>.cpp, which names the header.
#
# Object libraries built with the rest, not ctest tests: ninja recompiles only the units whose
# headers changed, where a test would compile all of them on every run. The units are compiled at
# -O0 without debug information or sanitizer instrumentation whatever the build type, since
# nothing of theirs is kept.
#
# Parsing <Eigen/Core> and <nlohmann/json.hpp> is most of a unit's time (about 1.5 s of CPU each on
# the CI machine, against a few tenths for the rest of most headers), so a unit whose header
# reaches one of them through its includes gets it precompiled instead. That changes no verdict:
# - a precompiled header is included first, and each of these is include-guarded, so when the
#   header's own chain of includes reaches it, that #include does nothing, and everything after it
#   compiles exactly as it does alone;
# - what the chain processes before reaching it is #include lines and preprocessor lines (checked
#   below: before its last #include a header holds nothing else), the standard library's headers,
#   which do not use Eigen or nlohmann-json, and agrimot headers that do not reach it — and those
#   are compiled here without it, so none of them can need it.
# So a header compiles here if and only if it compiles alone.
option(AGRIMOT_BUILD_HEADER_TESTS "Compile every public header on its own (about 85 s of CPU)" ON)
if(NOT AGRIMOT_BUILD_HEADER_TESTS)
  return()
endif()

set(precompiled_candidates "Eigen/Core" "nlohmann/json.hpp")

# The include roots of the core and of the enabled components, and every public header in them.
set(roots "agrimot=${PROJECT_SOURCE_DIR}/include")
foreach(component IN LISTS AGRIMOT_COMPONENTS)
  list(APPEND roots "${component}=${PROJECT_SOURCE_DIR}/adapters/${component}/include")
endforeach()
set(all_headers "")
foreach(entry IN LISTS roots)
  string(REGEX REPLACE "^[^=]+=" "" root "${entry}")
  file(GLOB_RECURSE headers CONFIGURE_DEPENDS RELATIVE "${root}" "${root}/agrimot/*.hpp")
  foreach(header IN LISTS headers)
    set_property(GLOBAL PROPERTY agrimot_header_file_${header} "${root}/${header}")
  endforeach()
  list(APPEND all_headers ${headers})
endforeach()

# The direct includes of each header, and the check that before its last #include a header holds
# only comments, blank lines and preprocessor lines (the argument above needs it).
foreach(header IN LISTS all_headers)
  get_property(file GLOBAL PROPERTY agrimot_header_file_${header})
  file(READ "${file}" text)
  set(text "\n${text}")
  string(REGEX MATCHALL "\n#include [<\"][^>\"]+[>\"]" include_lines "${text}")
  set(includes "")
  foreach(line IN LISTS include_lines)
    string(REGEX REPLACE "^\n#include [<\"]([^>\"]+)[>\"]$" "\\1" include "${line}")
    list(APPEND includes "${include}")
  endforeach()
  string(FIND "${text}" "\n#include " last REVERSE)
  if(last LESS 0)
    set(last 0)
  endif()
  string(SUBSTRING "${text}" 0 ${last} preamble)
  string(REPLACE "\\\n" " " preamble "${preamble}")
  string(REGEX REPLACE "//[^\n]*" "" preamble "${preamble}")
  string(REGEX REPLACE "\n#[^\n]*" "" preamble "${preamble}")
  string(STRIP "${preamble}" preamble)
  if(NOT preamble STREQUAL "")
    message(FATAL_ERROR "agrimot: ${file}: code before its last #include; tests/headers/ needs a "
                        "header's includes to come before its code")
  endif()
  set_property(GLOBAL PROPERTY agrimot_header_includes_${header} "${includes}")
endforeach()

# agrimot_header_reach(<header> <out>): every header that <header>'s chain of includes reaches,
# agrimot's and others'.
function(agrimot_header_reach header out)
  get_property(known GLOBAL PROPERTY agrimot_header_reach_${header} SET)
  if(NOT known)
    set(reach "")
    get_property(includes GLOBAL PROPERTY agrimot_header_includes_${header})
    foreach(include IN LISTS includes)
      list(APPEND reach "${include}")
      get_property(is_public GLOBAL PROPERTY agrimot_header_file_${include} SET)
      if(is_public)
        agrimot_header_reach("${include}" below)
        list(APPEND reach ${below})
      endif()
    endforeach()
    list(REMOVE_DUPLICATES reach)
    set_property(GLOBAL PROPERTY agrimot_header_reach_${header} "${reach}")
  endif()
  get_property(reach GLOBAL PROPERTY agrimot_header_reach_${header})
  set(${out} "${reach}" PARENT_SCOPE)
endfunction()

# agrimot_header_check(<name> <target> <include-root>): one unit per header under
# <include-root>/agrimot/, in object libraries agrimot_header_check_<name>[_<precompiled>], one per
# set of precompiled headers.
function(agrimot_header_check name target include_root)
  file(GLOB_RECURSE headers CONFIGURE_DEPENDS RELATIVE "${include_root}"
       "${include_root}/agrimot/*.hpp")
  set(groups "")
  foreach(header IN LISTS headers)
    agrimot_header_reach("${header}" reach)
    set(precompiled "")
    foreach(candidate IN LISTS precompiled_candidates)
      if(candidate IN_LIST reach)
        list(APPEND precompiled "${candidate}")
      endif()
    endforeach()
    string(MAKE_C_IDENTIFIER "${precompiled}" group)
    string(TOLOWER "${group}" group)
    if(NOT group IN_LIST groups)
      list(APPEND groups "${group}")
      set(sources_${group} "")
      set(precompiled_${group} "${precompiled}")
    endif()
    set(source "${CMAKE_CURRENT_BINARY_DIR}/${name}/${header}.cpp")
    file(CONFIGURE OUTPUT "${source}" CONTENT "#include <${header}>\n")
    list(APPEND sources_${group} "${source}")
  endforeach()
  foreach(group IN LISTS groups)
    set(check agrimot_header_check_${name})
    if(group)
      set(check "${check}_with_${group}")
    endif()
    add_library(${check} OBJECT ${sources_${group}})
    target_link_libraries(${check} PRIVATE ${target} agrimot_warnings)
    set_target_properties(${check} PROPERTIES UNITY_BUILD OFF)
    if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
      target_compile_options(${check} PRIVATE -O0 -g0 -fno-sanitize=all)
    endif()
    if(group)
      agrimot_header_check_pch(${group} "${precompiled_${group}}")
      target_precompile_headers(${check} REUSE_FROM agrimot_header_check_pch_${group})
    endif()
  endforeach()
endfunction()

# agrimot_header_check_pch(<group> <headers>): the target agrimot_header_check_pch_<group>, which
# precompiles <headers> once for the units of every component that use them; it sees the include
# directories of the core and of every enabled component.
function(agrimot_header_check_pch group headers)
  set(pch_target agrimot_header_check_pch_${group})
  if(TARGET ${pch_target})
    return()
  endif()
  file(CONFIGURE OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/pch.cpp"
       CONTENT "// Holds a precompiled header of the header checks.\n")
  add_library(${pch_target} OBJECT "${CMAKE_CURRENT_BINARY_DIR}/pch.cpp")
  target_link_libraries(${pch_target} PRIVATE agrimot::agrimot agrimot_warnings)
  foreach(component IN LISTS AGRIMOT_COMPONENTS)
    target_link_libraries(${pch_target} PRIVATE agrimot::${component})
  endforeach()
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${pch_target} PRIVATE -O0 -g0 -fno-sanitize=all)
  endif()
  set(pch "")
  foreach(header IN LISTS headers)
    list(APPEND pch "<${header}>")
  endforeach()
  target_precompile_headers(${pch_target} PRIVATE ${pch})
endfunction()

agrimot_header_check(agrimot agrimot::agrimot "${PROJECT_SOURCE_DIR}/include")
foreach(component IN LISTS AGRIMOT_COMPONENTS)
  agrimot_header_check(${component} agrimot::${component}
                       "${PROJECT_SOURCE_DIR}/adapters/${component}/include")
endforeach()
