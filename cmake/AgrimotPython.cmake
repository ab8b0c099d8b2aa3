# Finds what the Python package needs (a Python 3 interpreter with its development files, and
# pybind11) and declares AGRIMOT_BUILD_PYTHON: ON by default in a top-level build when both are
# found; ON without them is an error that names the Debian packages to install.
#
# The interpreter: the one given as -DPython3_EXECUTABLE=..., else Debian's /usr/bin/python3 where
# it exists (the interpreter python3-numpy, python3-scipy and python3-pytest install into, even
# when another python3 comes first on PATH), else the first Python 3 that CMake finds.

if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 3.8 QUIET COMPONENTS Interpreter Development.Module)
if(Python3_FOUND)
  # pybind11 2.10+ uses the interpreter found above (FindPython3 mode).
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
if(Python3_FOUND AND pybind11_FOUND)
  set(agrimot_python_found ON)
else()
  set(agrimot_python_found OFF)
endif()
if(AGRIMOT_TOP_LEVEL)
  set(agrimot_python_default ${agrimot_python_found})
else()
  set(agrimot_python_default OFF)
endif()
option(AGRIMOT_BUILD_PYTHON "Build the agrimot Python package (needs pybind11-dev, python3-dev)"
       ${agrimot_python_default})
if(AGRIMOT_BUILD_PYTHON AND NOT agrimot_python_found)
  message(FATAL_ERROR "agrimot: AGRIMOT_BUILD_PYTHON is ON but pybind11 or the Python 3 development "
                      "files are missing; install them: apt-get install pybind11-dev python3-dev")
endif()
