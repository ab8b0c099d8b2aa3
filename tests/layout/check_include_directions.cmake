# Checks the include directions of docs/architecture.md: every #include of an agrimot header in
# the core's layers and in the components names a folder the table allows.
#   cmake -DROOT=<source dir> -P check_include_directions.cmake
cmake_policy(VERSION 3.16)

# Per folder: the folders of agrimot headers it may include (besides itself).
set(allowed_core "")
set(allowed_filter "core")
set(allowed_assign "core")
set(allowed_track "core;filter;assign")
set(allowed_perception "core;track/detection.hpp")
set(allowed_dataset "core;perception")
set(allowed_eval "core;assign")
set(core_layers core filter assign track perception dataset eval)
set(components io sim opencv l515 abb)

set(violations "")
# check_folder(<folder of headers> <own name> <allowed list>)
function(check_folder dir self allowed)
  file(GLOB_RECURSE headers "${dir}/*.hpp")
  foreach(header IN LISTS headers)
    file(STRINGS "${header}" lines REGEX "^#include [<\"]agrimot/")
    foreach(line IN LISTS lines)
      string(REGEX REPLACE "^#include [<\"]agrimot/([^>\"]+)[>\"].*" "\\1" path "${line}")
      string(REGEX REPLACE "/.*" "" folder "${path}")
      if(folder STREQUAL self OR folder STREQUAL "version.hpp")
        continue()
      endif()
      if(NOT folder IN_LIST allowed AND NOT path IN_LIST allowed)
        file(RELATIVE_PATH shown "${ROOT}" "${header}")
        list(APPEND violations "${shown} includes agrimot/${path}")
      endif()
    endforeach()
  endforeach()
  set(violations "${violations}" PARENT_SCOPE)
endfunction()

foreach(layer IN LISTS core_layers)
  check_folder("${ROOT}/include/agrimot/${layer}" ${layer} "${allowed_${layer}}")
endforeach()
foreach(component IN LISTS components)
  # A component may include the core and nothing of another component.
  check_folder("${ROOT}/adapters/${component}/include/agrimot/${component}" ${component}
               "${core_layers}")
endforeach()

if(violations)
  list(JOIN violations "\n  " text)
  message(FATAL_ERROR "includes against docs/architecture.md:\n  ${text}")
endif()
message(STATUS "include directions as in docs/architecture.md")
