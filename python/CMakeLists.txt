# The agrimot Python package: the pybind11 extension `agrimot._agrimot` and the pure-Python files
# of python/agrimot/, laid out in <build dir>/python/agrimot/ so that
#   PYTHONPATH=<build dir>/python python3 -c "import agrimot"
# works without installing, and installed by `cmake --install` where the interpreter finds it.

if(NOT AGRIMOT_WITH_IO)
  message(FATAL_ERROR "agrimot: the Python package reads MOTChallenge files and needs agrimot::io; "
                      "install nlohmann-json3-dev (or -DAGRIMOT_BUILD_PYTHON=OFF)")
endif()

if(NOT AGRIMOT_WITH_SIM)
  message(FATAL_ERROR "agrimot: the Python package's simulated frames (agrimot.simulate_plant) need "
                      "agrimot::sim; configure with -DAGRIMOT_WITH_SIM=ON (it needs no library) "
                      "(or -DAGRIMOT_BUILD_PYTHON=OFF)")
endif()

set(AGRIMOT_PYTHON_PACKAGE_DIR "${PROJECT_BINARY_DIR}/python/agrimot")

pybind11_add_module(agrimot_python MODULE
  src/module.cpp
  src/errors.cpp
  src/assignment.cpp
  src/tracker.cpp
  src/tracker_arrays.cpp
  src/tracker_config.cpp
  src/perception.cpp
  src/camera.cpp
  src/sphere_fit.cpp
  src/lift.cpp
  src/perception_inputs.cpp
  src/mask_inputs.cpp
  src/lift_options.cpp
  src/metrics.cpp
  src/mot_input.cpp
  src/simulation.cpp)
target_link_libraries(agrimot_python PRIVATE agrimot::agrimot agrimot::io agrimot::sim
                                             agrimot_warnings)
set_target_properties(agrimot_python PROPERTIES
  OUTPUT_NAME _agrimot
  LIBRARY_OUTPUT_DIRECTORY "${AGRIMOT_PYTHON_PACKAGE_DIR}"
  # One directory for every configuration (multi-config generators too).
  LIBRARY_OUTPUT_DIRECTORY_DEBUG "${AGRIMOT_PYTHON_PACKAGE_DIR}"
  LIBRARY_OUTPUT_DIRECTORY_RELEASE "${AGRIMOT_PYTHON_PACKAGE_DIR}"
  LIBRARY_OUTPUT_DIRECTORY_RELWITHDEBINFO "${AGRIMOT_PYTHON_PACKAGE_DIR}"
  CXX_VISIBILITY_PRESET hidden
  # One translation unit: pybind11 and the library's templates are compiled once, not once per
  # source (61 s of CPU instead of 184 s for the sixteen sources, clang++ -O1).
  UNITY_BUILD ON
  UNITY_BUILD_BATCH_SIZE 0)
# The Python interpreter is not built with the sanitizers, so an instrumented extension could not
# be loaded into it: the bindings are compiled without them (the library code they call is tested
# instrumented by the C++ tests), and optimised in Debug builds so that the Python tests' thousands
# of solves stay quick.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(agrimot_python PRIVATE -fno-sanitize=all "$<$<CONFIG:Debug>:-O1>")
  target_link_options(agrimot_python PRIVATE -fno-sanitize=all)
endif()

# The pure-Python part of the package, copied beside the extension at build time.
file(GLOB agrimot_python_sources CONFIGURE_DEPENDS
     "${CMAKE_CURRENT_SOURCE_DIR}/agrimot/*.py" "${CMAKE_CURRENT_SOURCE_DIR}/agrimot/*.pyi"
     "${CMAKE_CURRENT_SOURCE_DIR}/agrimot/py.typed")
set(agrimot_python_copies "")
foreach(source IN LISTS agrimot_python_sources)
  get_filename_component(name "${source}" NAME)
  add_custom_command(
    OUTPUT "${AGRIMOT_PYTHON_PACKAGE_DIR}/${name}"
    COMMAND ${CMAKE_COMMAND} -E copy_if_different "${source}" "${AGRIMOT_PYTHON_PACKAGE_DIR}/${name}"
    DEPENDS "${source}"
    COMMENT "agrimot Python package: ${name}")
  list(APPEND agrimot_python_copies "${AGRIMOT_PYTHON_PACKAGE_DIR}/${name}")
endforeach()
add_custom_target(agrimot_python_files ALL DEPENDS ${agrimot_python_copies})
add_dependencies(agrimot_python agrimot_python_files)

if(AGRIMOT_INSTALL)
  # Where the interpreter looks under the install prefix: the entry of its site-packages list that
  # lies under CMAKE_INSTALL_PREFIX (for Debian's /usr/bin/python3 and the default prefix
  # /usr/local, lib/python3.X/dist-packages), else lib/python3.X/site-packages.
  execute_process(
    COMMAND "${Python3_EXECUTABLE}" -c
      "import site, sys; print('\\n'.join(site.getsitepackages()))"
    OUTPUT_VARIABLE agrimot_site_dirs OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE status)
  set(agrimot_python_dir "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages")
  if(status EQUAL 0)
    string(REPLACE "\n" ";" agrimot_site_dirs "${agrimot_site_dirs}")
    foreach(dir IN LISTS agrimot_site_dirs)
      file(RELATIVE_PATH relative "${CMAKE_INSTALL_PREFIX}" "${dir}")
      if(NOT relative MATCHES "^\\.\\./" AND NOT IS_ABSOLUTE "${relative}" AND
         relative MATCHES "^lib/")
        set(agrimot_python_dir "${relative}")
        break()
      endif()
    endforeach()
  endif()
  set(AGRIMOT_INSTALL_PYTHONDIR "${agrimot_python_dir}" CACHE STRING
      "Where the agrimot Python package is installed, relative to the prefix")
  install(TARGETS agrimot_python LIBRARY DESTINATION "${AGRIMOT_INSTALL_PYTHONDIR}/agrimot")
  install(FILES ${agrimot_python_sources} DESTINATION "${AGRIMOT_INSTALL_PYTHONDIR}/agrimot")
endif()
