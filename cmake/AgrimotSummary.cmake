# One line per optional part, so a configure log says what was built.
set(agrimot_on "core")
foreach(component IN LISTS AGRIMOT_COMPONENTS)
  string(APPEND agrimot_on " ${component}")
endforeach()
set(agrimot_off "")
foreach(name IO SIM OPENCV L515 ABB)
  if(NOT AGRIMOT_WITH_${name})
    string(TOLOWER ${name} lower)
    string(APPEND agrimot_off " ${lower}")
  endif()
endforeach()
if(agrimot_off STREQUAL "")
  set(agrimot_off " none")
endif()
message(STATUS "agrimot ${PROJECT_VERSION}: components on: ${agrimot_on}; off:${agrimot_off}")
message(STATUS "agrimot: tests ${AGRIMOT_BUILD_TESTS}, examples ${AGRIMOT_BUILD_EXAMPLES}, "
               "benchmarks ${AGRIMOT_BUILD_BENCHMARKS}, python ${AGRIMOT_BUILD_PYTHON}, "
               "install ${AGRIMOT_INSTALL}")
if(AGRIMOT_BUILD_PYTHON)
  message(STATUS "agrimot: Python package for ${Python3_EXECUTABLE} (${Python3_VERSION}), "
                 "pybind11 ${pybind11_VERSION}")
endif()
