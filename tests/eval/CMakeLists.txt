# Evaluation layer: HOTA, CLEAR-MOT, identity, counting, detection, height steps; and the
# MOTChallenge files and the agrimot-eval tool that use agrimot::io.
set(eval_sources
  box_iou_test.cpp
  clear_mot_test.cpp
  counting_test.cpp
  detection_counts_test.cpp
  frame_boxes_test.cpp
  height_steps_test.cpp
  hota_test.cpp
  identity_test.cpp
  matching_ties_test.cpp
  scipy_compatible_lsap_test.cpp)
set(eval_libs "")
if(TARGET agrimot::io)
  list(APPEND eval_sources mot_real_test.cpp mot_txt_test.cpp)
  list(APPEND eval_libs agrimot::io)
  find_package(CLI11 CONFIG QUIET)
  set(with_cli ${AGRIMOT_BUILD_EXAMPLES})
  if(NOT CLI11_FOUND)
    set(with_cli OFF)
  endif()
  if(with_cli)
    list(APPEND eval_sources agrimot_eval_cli_test.cpp)
  endif()
endif()

agrimot_add_test(agrimot_eval_tests SOURCES ${eval_sources} LIBS ${eval_libs})

if(with_cli)
  target_compile_definitions(agrimot_eval_tests PRIVATE
    AGRIMOT_EVAL_EXE="$<TARGET_FILE:agrimot-eval>")
  add_dependencies(agrimot_eval_tests agrimot-eval)
endif()
