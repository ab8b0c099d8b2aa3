# Consumer tests: a tiny program built as a project of its own against agrimot in each of the three
# ways a user consumes it — the installed package, FetchContent, add_subdirectory — plus a
# find_package that asks for a component that was not installed and must fail clearly.

set(consume_prefix "${CMAKE_CURRENT_BINARY_DIR}/prefix")
set(consume_options
  "-DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}"
  "-DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE}"
  "-DCMAKE_CXX_FLAGS=${CMAKE_CXX_FLAGS}"
  "-DCMAKE_EXE_LINKER_FLAGS=${CMAKE_EXE_LINKER_FLAGS}"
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
      --build-options ${consume_options} ${ARGN}
      --test-command consumer)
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
  PASS_REGULAR_EXPRESSION "agrimot component 'nonexistent' is not installed here")
