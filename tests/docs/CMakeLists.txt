# Every ```cpp block in README.md and docs/*.md is a complete program: each is extracted at
# configure time, compiled with the project's warnings, and run as a test, so the documentation
# cannot drift from the code. Blocks that show fragments use another fence tag (```c++ or ```text).

file(GLOB agrimot_doc_files "${PROJECT_SOURCE_DIR}/docs/*.md")
list(PREPEND agrimot_doc_files "${PROJECT_SOURCE_DIR}/README.md")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${agrimot_doc_files})

foreach(doc IN LISTS agrimot_doc_files)
  file(READ "${doc}" text)
  # Semicolons would split the CMake list of blocks: park them and restore them per block.
  string(REPLACE ";" "@AGRIMOT_SEMICOLON@" text "${text}")
  string(REGEX MATCHALL "```cpp\n[^`]*```" blocks "${text}")
  get_filename_component(stem "${doc}" NAME_WE)
  string(TOLOWER "${stem}" stem)
  set(index 0)
  foreach(block IN LISTS blocks)
    string(REGEX REPLACE "^```cpp\n" "" code "${block}")
    string(REGEX REPLACE "```$" "" code "${code}")
    string(REPLACE "@AGRIMOT_SEMICOLON@" ";" code "${code}")
    set(target "agrimot_docs_${stem}_${index}")
    file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/${target}.cpp" "${code}")
    add_executable(${target} "${CMAKE_CURRENT_BINARY_DIR}/${target}.cpp")
    set(libs agrimot::agrimot)
    set(available TRUE)
    foreach(component io sim opencv l515 abb)
      if(code MATCHES "agrimot/${component}/")
        if(TARGET agrimot::${component})
          list(APPEND libs agrimot::${component})
        else()
          set(available FALSE)
        endif()
      endif()
    endforeach()
    if(NOT available)
      message(STATUS "agrimot: ${stem}.md block ${index} needs a component that is off; not built")
      math(EXPR index "${index} + 1")
      continue()
    endif()
    target_link_libraries(${target} PRIVATE ${libs} agrimot_warnings)
    # Checks, not programs to debug: no debug information, which would double their compile time.
    if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
      target_compile_options(${target} PRIVATE -g0)
    endif()
    add_test(NAME "agrimot_docs_snippets: ${stem}.md block ${index}" COMMAND ${target})
    math(EXPR index "${index} + 1")
  endforeach()
endforeach()

# The README's quick start is examples/minimal_tracking.cpp, quoted verbatim.
add_test(NAME "agrimot_docs_snippets: README quotes examples/minimal_tracking.cpp"
  COMMAND ${CMAKE_COMMAND}
    -DDOC=${PROJECT_SOURCE_DIR}/README.md
    -DSOURCE=${PROJECT_SOURCE_DIR}/examples/minimal_tracking.cpp
    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_quoted.cmake)
