agrimot_add_test(agrimot_track_tests
  SOURCES
    association_test.cpp
    bad_input_test.cpp
    deferred_prediction_test.cpp
    five_fruits_test.cpp
    gated_assignment_test.cpp
    lifecycle_test.cpp
    memory_test.cpp
    motion_test.cpp
    probe_columns_test.cpp
    spatial_index_test.cpp)

find_package(CLI11 CONFIG QUIET)
if(AGRIMOT_BUILD_EXAMPLES AND CLI11_FOUND AND AGRIMOT_WITH_IO)
  agrimot_add_test(agrimot_track_cli_tests SOURCES agrimot_track_cli_test.cpp LIBS agrimot::io)
  target_compile_definitions(agrimot_track_cli_tests PRIVATE
    AGRIMOT_TRACK_EXE="$<TARGET_FILE:agrimot-track>")
  add_dependencies(agrimot_track_cli_tests agrimot-track)
endif()

# Replaces the global operator new to count allocations, so it is an executable of its own.
agrimot_add_test(agrimot_track_allocation_tests SOURCES allocation_test.cpp)
