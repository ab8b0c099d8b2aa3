# The C++ of README.md and docs/*.md is compiled, so the documentation cannot drift from the code:
# - every ```cpp block is a complete program: compiled with the project's warnings and run as a test;
# - every ```c++ block is a fragment: compiled (not run) as the body of a function after
#   fragment_prelude.hpp, which declares the names fragments use without declaring them (a tracker,
#   a frame's detections, ...); the fragment's #include lines are moved before the function.
# Blocks that are neither (output, shell, CMake) use another fence tag.

file(GLOB agrimot_doc_files "${PROJECT_SOURCE_DIR}/docs/*.md")
list(PREPEND agrimot_doc_files "${PROJECT_SOURCE_DIR}/README.md")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${agrimot_doc_files})

# agrimot_doc_blocks(<out-list> <tag> <text>): the contents of the blocks fenced ```<tag> in <text>,
# with their semicolons parked as @AGRIMOT_SEMICOLON@ (they would split the CMake list).
function(agrimot_doc_blocks out tag text)
  string(REPLACE ";" "@AGRIMOT_SEMICOLON@" text "${text}")
  string(REGEX MATCHALL "```${tag}\n[^`]*```" blocks "${text}")
  set(codes "")
  foreach(block IN LISTS blocks)
    string(REGEX REPLACE "^```${tag}\n" "" code "${block}")
    string(REGEX REPLACE "```$" "" code "${code}")
    list(APPEND codes "${code}")
  endforeach()
  set(${out} "${codes}" PARENT_SCOPE)
endfunction()

# agrimot_doc_libs(<out-libs> <out-available> <code>): the targets <code> needs (agrimot::agrimot
# and each component whose headers it includes), and whether all of them are built.
function(agrimot_doc_libs out_libs out_available code)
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
  set(${out_libs} "${libs}" PARENT_SCOPE)
  set(${out_available} ${available} PARENT_SCOPE)
endfunction()

set(fragment_sources "")
set(fragment_libs "")
foreach(doc IN LISTS agrimot_doc_files)
  file(READ "${doc}" text)
  get_filename_component(stem "${doc}" NAME_WE)
  string(TOLOWER "${stem}" stem)

  agrimot_doc_blocks(programs "cpp" "${text}")
  set(index 0)
  foreach(code IN LISTS programs)
    string(REPLACE "@AGRIMOT_SEMICOLON@" ";" code "${code}")
    agrimot_doc_libs(libs available "${code}")
    if(NOT available)
      message(STATUS "agrimot: ${stem}.md block ${index} needs a component that is off; not built")
    else()
      set(target "agrimot_docs_${stem}_${index}")
      file(CONFIGURE OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/${target}.cpp" CONTENT "${code}" @ONLY)
      add_executable(${target} "${CMAKE_CURRENT_BINARY_DIR}/${target}.cpp")
      target_link_libraries(${target} PRIVATE ${libs} agrimot_warnings)
      # Checks that the programs build and run as shown, not programs to debug: no debug
      # information, and no sanitizer instrumentation (the library code they call runs
      # instrumented in the unit tests), which together cost them about a sixth more compile time.
      if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
        target_compile_options(${target} PRIVATE -g0 -fno-sanitize=all)
      endif()
      # A program that renders the simulated greenhouse is compute-bound, like the sim tests.
      if(code MATCHES "agrimot/sim/")
        agrimot_optimize_in_debug(${target} UNINSTRUMENTED)
      endif()
      add_test(NAME "agrimot_docs_snippets: ${stem}.md block ${index}" COMMAND ${target})
    endif()
    math(EXPR index "${index} + 1")
  endforeach()

  agrimot_doc_blocks(fragments "c\\+\\+" "${text}")
  set(index 0)
  foreach(code IN LISTS fragments)
    string(REPLACE "@AGRIMOT_SEMICOLON@" ";" code "${code}")
    agrimot_doc_libs(libs available "${code}")
    if(NOT available)
      message(STATUS "agrimot: ${stem}.md fragment ${index} needs a component that is off; not built")
    else()
      string(REGEX MATCHALL "#include [^\n]*\n" includes "${code}")
      string(REGEX REPLACE "#include [^\n]*\n" "" body "${code}")
      list(JOIN includes "" includes)
      set(source "${CMAKE_CURRENT_BINARY_DIR}/agrimot_docs_${stem}_fragment_${index}.cpp")
      file(CONFIGURE OUTPUT "${source}" CONTENT
"// ${stem}.md, fragment ${index} (a ```c++ block), compiled by tests/docs/CMakeLists.txt.
#include \"fragment_prelude.hpp\"
${includes}
namespace agrimot_docs {
void ${stem}_fragment_${index}() {
${body}}
}  // namespace agrimot_docs
" @ONLY)
      list(APPEND fragment_sources "${source}")
      list(APPEND fragment_libs ${libs})
    endif()
    math(EXPR index "${index} + 1")
  endforeach()
endforeach()

# The fragments: compiled into one object library (none is run, so nothing is linked).
if(fragment_sources)
  list(REMOVE_DUPLICATES fragment_libs)
  add_library(agrimot_docs_fragments OBJECT ${fragment_sources})
  target_include_directories(agrimot_docs_fragments PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  target_link_libraries(agrimot_docs_fragments PRIVATE ${fragment_libs} agrimot_warnings)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(agrimot_docs_fragments PRIVATE -g0 -fno-sanitize=all)
  endif()
endif()

# The README's quick start is examples/minimal_tracking.cpp, quoted verbatim.
add_test(NAME "agrimot_docs_snippets: README quotes examples/minimal_tracking.cpp"
  COMMAND ${CMAKE_COMMAND}
    -DDOC=${PROJECT_SOURCE_DIR}/README.md
    -DSOURCE=${PROJECT_SOURCE_DIR}/examples/minimal_tracking.cpp
    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_quoted.cmake)
