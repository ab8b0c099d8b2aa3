# Small programs and the command-line tools; binaries land in <build>/bin.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin")

add_executable(minimal_tracking minimal_tracking.cpp)
target_link_libraries(minimal_tracking PRIVATE agrimot::agrimot agrimot_warnings)

find_package(CLI11 CONFIG QUIET)
if(NOT CLI11_FOUND OR NOT AGRIMOT_WITH_IO)
  message(STATUS "agrimot: command-line tools skipped (they need libcli11-dev and nlohmann-json3-dev)")
  return()
endif()

add_subdirectory(track)
add_subdirectory(eval)
if(AGRIMOT_WITH_SIM)
  add_subdirectory(sim)
  add_subdirectory(experiment)
endif()
