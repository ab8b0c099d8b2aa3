# The tools' shared code (examples/common) and the contract every tool keeps
# (docs/robustness.md): exit status, error line, outputs written completely or not at all.
find_package(CLI11 CONFIG REQUIRED)  # present: the tools were built with it
agrimot_add_test(agrimot_tools_tests SOURCES output_file_test.cpp tool_contract_test.cpp
  LIBS agrimot::io CLI11::CLI11)
target_include_directories(agrimot_tools_tests PRIVATE "${PROJECT_SOURCE_DIR}/examples")
target_compile_definitions(agrimot_tools_tests PRIVATE
  AGRIMOT_TRACK_EXE="$<TARGET_FILE:agrimot-track>"
  AGRIMOT_EVAL_EXE="$<TARGET_FILE:agrimot-eval>"
  AGRIMOT_SIM_EXE="$<TARGET_FILE:agrimot-sim>"
  AGRIMOT_EXPERIMENT_EXE="$<TARGET_FILE:agrimot-experiment>")
add_dependencies(agrimot_tools_tests agrimot-track agrimot-eval agrimot-sim agrimot-experiment)
