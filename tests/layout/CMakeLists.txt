# The include directions of docs/architecture.md, checked on every header of the core and the
# components.
add_test(NAME "agrimot_layout: includes follow docs/architecture.md"
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_include_directions.cmake)
