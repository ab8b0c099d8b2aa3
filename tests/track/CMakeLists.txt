agrimot_add_test(agrimot_track_tests
  SOURCES
    all_or_nothing_test.cpp
    association_test.cpp
    bad_input_test.cpp
    deferred_prediction_test.cpp
    five_fruits_test.cpp
    float_tracker_test.cpp
    gated_assignment_test.cpp
    lifecycle_test.cpp
    memory_test.cpp
    motion_test.cpp
    pair_limit_test.cpp
    probe_columns_test.cpp
    soak_test.cpp
    spatial_index_test.cpp
    tracker_state_test.cpp
    user_model_test.cpp
  OPTIMIZED)

find_package(CLI11 CONFIG QUIET)
if(AGRIMOT_BUILD_EXAMPLES AND CLI11_FOUND AND AGRIMOT_WITH_IO)
  agrimot_add_test(agrimot_track_cli_tests SOURCES agrimot_track_cli_test.cpp LIBS agrimot::io)
  target_compile_definitions(agrimot_track_cli_tests PRIVATE
    AGRIMOT_TRACK_EXE="$<TARGET_FILE:agrimot-track>")
  add_dependencies(agrimot_track_cli_tests agrimot-track)
endif()

# Replaces the global operator new to count allocations: an executable of its own, optimised and
# without the sanitizers' instrumentation, as a user's release build runs the tracker.
agrimot_add_test(agrimot_track_allocation_tests SOURCES allocation_test.cpp OPTIMIZED UNINSTRUMENTED)

# A motion model that misses a requirement is rejected with one sentence naming it
# (filter/motion_model.hpp): each program in model_requirements/ must fail to compile, saying so,
# with at most two errors.
# agrimot_model_rejected_test(<source> <expected sentence (regex)>)
function(agrimot_model_rejected_test source expected)
  add_test(NAME "agrimot_model_requirements: ${source} is rejected"
    COMMAND ${CMAKE_COMMAND}
      -DCOMPILER=${CMAKE_CXX_COMPILER}
      -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/model_requirements/${source}
      "-DINCLUDES=${PROJECT_SOURCE_DIR}/include;${EIGEN3_INCLUDE_DIR}"
      "-DEXPECTED=${expected}"
      -DMAX_ERRORS=2
      -P ${CMAKE_CURRENT_SOURCE_DIR}/model_requirements/check_rejected.cmake)
endfunction()
get_target_property(EIGEN3_INCLUDE_DIR Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
agrimot_model_rejected_test(missing_scalar.cpp "A motion model needs `using ScalarType")
agrimot_model_rejected_test(missing_transition.cpp "A motion model needs `StateMatrix F\\(ScalarType dt\\) const`")
agrimot_model_rejected_test(planar_model.cpp "The tracker measures a 3D position")
agrimot_model_rejected_test(no_process_noise_setter.cpp "Tracker\\(config\\) gives config.process_noise")

# Const members (tracks(), find(), confirmed_count()) called from several threads at once, under
# ThreadSanitizer, in a project of its own (see concurrent_readers/CMakeLists.txt).
add_test(NAME "agrimot_concurrent_readers: const members are race-free under ThreadSanitizer"
  COMMAND ${CMAKE_CTEST_COMMAND}
    --build-and-test "${CMAKE_CURRENT_SOURCE_DIR}/concurrent_readers"
                     "${CMAKE_CURRENT_BINARY_DIR}/concurrent_readers"
    --build-generator "${CMAKE_GENERATOR}"
    --build-options "-DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}" "-DCMAKE_BUILD_TYPE=RelWithDebInfo"
                    "-DAGRIMOT_INCLUDE_DIR=${PROJECT_SOURCE_DIR}/include"
    --test-command concurrent_readers)
set_tests_properties("agrimot_concurrent_readers: const members are race-free under ThreadSanitizer"
  PROPERTIES ENVIRONMENT "TSAN_OPTIONS=halt_on_error=1:exitcode=66" COST 20)
