# Included by a consumer project after it has found agrimot with the io and sim components: each
# component's headers are reached by linking that component, and by linking agrimot::agrimot
# alone they are not (each component has an include root of its own, in the build tree and once
# installed). The consumer's tests (ctest in its build folder):
# - isolation.core_cannot_include_<component>: building a program that includes a header of the
#   component and links agrimot::agrimot alone fails because the header is not found;
# - the program that links the component is built with the rest of the project.

enable_testing()
set(isolation_headers io "agrimot/io/pcd.hpp" sim "agrimot/sim/plant.hpp")
while(isolation_headers)
  list(POP_FRONT isolation_headers component header)
  set(source "${CMAKE_CURRENT_BINARY_DIR}/includes_${component}.cpp")
  file(CONFIGURE OUTPUT "${source}" CONTENT "#include <${header}>\n\nint main() { return 0; }\n")

  add_executable(${component}_reaches_${component} "${source}")
  target_link_libraries(${component}_reaches_${component} PRIVATE agrimot::${component})

  add_executable(core_reaches_${component} EXCLUDE_FROM_ALL "${source}")
  target_link_libraries(core_reaches_${component} PRIVATE agrimot::agrimot)
  add_test(NAME isolation.core_cannot_include_${component}
    COMMAND ${CMAKE_COMMAND} --build "${CMAKE_BINARY_DIR}" --target core_reaches_${component})
  # GCC's message, then Clang's.
  string(REPLACE "." "\\." escaped "${header}")
  set_tests_properties(isolation.core_cannot_include_${component} PROPERTIES
    PASS_REGULAR_EXPRESSION "${escaped}: No such file or directory|'${escaped}' file not found")
endwhile()
