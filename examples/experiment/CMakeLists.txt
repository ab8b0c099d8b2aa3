# agrimot-experiment: the paper's experiment end to end; plot_results.py draws its figures.
find_package(Threads REQUIRED)
add_executable(agrimot-experiment agrimot_experiment.cpp)
target_link_libraries(agrimot-experiment PRIVATE
  agrimot::io agrimot::sim CLI11::CLI11 Threads::Threads agrimot_warnings)
# The script is found next to the executable (copied there at build time), else in the sources.
set(plot_script "${CMAKE_CURRENT_SOURCE_DIR}/plot_results.py")
target_compile_definitions(agrimot-experiment PRIVATE AGRIMOT_PLOT_SCRIPT="${plot_script}")
add_custom_command(TARGET agrimot-experiment POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E copy_if_different "${plot_script}"
          "$<TARGET_FILE_DIR:agrimot-experiment>/plot_results.py"
  VERBATIM)
# A run is compute-bound (rendering, sphere fits): optimised in Debug builds too, so that a small
# run, and the tool tests, take seconds rather than minutes.
agrimot_optimize_in_debug(agrimot-experiment)
