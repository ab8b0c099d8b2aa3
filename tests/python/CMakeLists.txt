# The Python package's tests: one ctest test per test_*.py file, each run by pytest (Debian's
# python3-pytest) with the package of this build first on PYTHONPATH. The tests compare against
# numpy and scipy (python3-numpy, python3-scipy) in the same run.

execute_process(
  COMMAND "${Python3_EXECUTABLE}" -c "import numpy, pytest, scipy"
  RESULT_VARIABLE agrimot_python_test_modules OUTPUT_QUIET ERROR_QUIET)
if(NOT agrimot_python_test_modules EQUAL 0)
  message(FATAL_ERROR "agrimot: the Python tests need numpy, scipy and pytest for "
                      "${Python3_EXECUTABLE}; install them: apt-get install python3-numpy "
                      "python3-scipy python3-pytest (or -DAGRIMOT_BUILD_PYTHON=OFF)")
endif()

set(agrimot_python_test_environment
  "PYTHONPATH=${PROJECT_BINARY_DIR}/python"
  "PYTHONDONTWRITEBYTECODE=1"
  "AGRIMOT_TEST_DATA_DIR=${AGRIMOT_TEST_DATA_DIR}")
if(TARGET agrimot-track)
  list(APPEND agrimot_python_test_environment "AGRIMOT_TRACK_EXE=$<TARGET_FILE:agrimot-track>")
endif()
if(TARGET agrimot-eval)
  list(APPEND agrimot_python_test_environment "AGRIMOT_EVAL_EXE=$<TARGET_FILE:agrimot-eval>")
endif()

file(GLOB agrimot_python_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.py")
foreach(test_file IN LISTS agrimot_python_tests)
  get_filename_component(stem "${test_file}" NAME_WE)
  string(REGEX REPLACE "^test_" "" name "${stem}")
  add_test(NAME python.${name}
    COMMAND "${Python3_EXECUTABLE}" -m pytest -q -p no:cacheprovider "${test_file}"
    WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}")
  set_tests_properties(python.${name} PROPERTIES ENVIRONMENT "${agrimot_python_test_environment}")
endforeach()
