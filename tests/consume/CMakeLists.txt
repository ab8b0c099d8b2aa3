# Consumer tests: a tiny program built as a project of its own against agrimot in each of the three
# ways a user consumes it — the installed package, FetchContent, add_subdirectory — plus a
# find_package that asks for a component that was not installed and must fail clearly. The
# installed package and add_subdirectory also check that a component's headers are reached only
# by linking the component (isolation.cmake). Each project's own tests run with ctest.

set(consume_prefix "${CMAKE_CURRENT_BINARY_DIR}/prefix")
# The projects check packaging, not the library's code (which the unit tests run instrumented):
# built with this build's compiler and that compiler's default flags, as a user's project is.
set(consume_options
  "-DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}"
  "-DAGRIMOT_CONSUMER_MAIN=${CMAKE_CURRENT_SOURCE_DIR}/consumer_main.cpp")

add_test(NAME consume.install
  COMMAND ${CMAKE_COMMAND} --install "${PROJECT_BINARY_DIR}" --prefix "${consume_prefix}")
set_tests_properties(consume.install PROPERTIES FIXTURES_SETUP agrimot_installed)

# agrimot_consumer_test(<name> <extra -D options...>)
function(agrimot_consumer_test name)
  add_test(NAME consume.${name}
    COMMAND ${CMAKE_CTEST_COMMAND}
      --build-and-test "${CMAKE_CURRENT_SOURCE_DIR}/${name}" "${CMAKE_CURRENT_BINARY_DIR}/${name}"
      --build-generator "${CMAKE_GENERATOR}"
      --build-run-dir "${CMAKE_CURRENT_BINARY_DIR}/${name}"
      --build-options ${consume_options} ${ARGN}
      --test-command ${CMAKE_CTEST_COMMAND} --output-on-failure)
  # A project configured and built: started early (see agrimot_add_test's COST).
  set_tests_properties(consume.${name} PROPERTIES COST 20)
endfunction()

agrimot_consumer_test(find_package "-DCMAKE_PREFIX_PATH=${consume_prefix}")
set_tests_properties(consume.find_package PROPERTIES FIXTURES_REQUIRED agrimot_installed)
agrimot_consumer_test(fetch_content "-DAGRIMOT_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
agrimot_consumer_test(add_subdirectory "-DAGRIMOT_SOURCE_DIR=${PROJECT_SOURCE_DIR}")

add_test(NAME consume.missing_component
  COMMAND ${CMAKE_COMMAND} -S "${CMAKE_CURRENT_SOURCE_DIR}/missing_component"
          -B "${CMAKE_CURRENT_BINARY_DIR}/missing_component" "-DCMAKE_PREFIX_PATH=${consume_prefix}")
set_tests_properties(consume.missing_component PROPERTIES
  FIXTURES_REQUIRED agrimot_installed
  PASS_REGULAR_EXPRESSION "agrimot has no component 'nonexistent' \\(components: io sim opencv l515 abb\\)")

# Configuring agrimot itself without a dependency it needs names the Debian package to install.
# agrimot_configure_failure_test(<name> <expected message> <-D options...>)
function(agrimot_configure_failure_test name expected)
  add_test(NAME configure.${name}
    COMMAND ${CMAKE_COMMAND} -S "${PROJECT_SOURCE_DIR}" -B "${CMAKE_CURRENT_BINARY_DIR}/${name}"
            -DAGRIMOT_BUILD_TESTS=OFF -DAGRIMOT_BUILD_EXAMPLES=OFF ${ARGN})
  set_tests_properties(configure.${name} PROPERTIES PASS_REGULAR_EXPRESSION "${expected}")
endfunction()

agrimot_configure_failure_test(without_eigen "apt-get install libeigen3-dev"
  -DCMAKE_DISABLE_FIND_PACKAGE_Eigen3=ON)
agrimot_configure_failure_test(opencv_on_without_opencv "apt-get install libopencv-dev"
  -DAGRIMOT_WITH_OPENCV=ON -DCMAKE_DISABLE_FIND_PACKAGE_OpenCV=ON)
agrimot_configure_failure_test(io_on_without_nlohmann "apt-get install nlohmann-json3-dev"
  -DAGRIMOT_WITH_IO=ON -DCMAKE_DISABLE_FIND_PACKAGE_nlohmann_json=ON)
agrimot_configure_failure_test(python_on_without_pybind11 "apt-get install pybind11-dev"
  -DAGRIMOT_BUILD_PYTHON=ON -DCMAKE_DISABLE_FIND_PACKAGE_pybind11=ON)

# The Python package as installed: imported by the interpreter it was built for, from the prefix
# (AGRIMOT_INSTALL_PYTHONDIR under it), with nothing of the build folder on its path.
if(TARGET agrimot_python)
  add_test(NAME consume.python
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/python_import.py" "${consume_prefix}")
  set_tests_properties(consume.python PROPERTIES
    FIXTURES_REQUIRED agrimot_installed
    ENVIRONMENT "PYTHONPATH=${consume_prefix}/${AGRIMOT_INSTALL_PYTHONDIR};PYTHONDONTWRITEBYTECODE=1")
endif()
