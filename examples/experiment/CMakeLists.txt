# agrimot-experiment: the paper's experiment end to end; plot_results.py draws its figures.
# The experiment driver (preset sweeps, plants run on threads, the report) is application code:
# a target of its own for the tool and its tests, never installed. Its headers are included as
# "experiment/<name>.hpp".
find_package(Threads REQUIRED)
add_library(agrimot_experiment_driver INTERFACE)
target_include_directories(agrimot_experiment_driver INTERFACE "${PROJECT_SOURCE_DIR}/examples")
target_link_libraries(agrimot_experiment_driver INTERFACE agrimot::sim Threads::Threads)

add_executable(agrimot-experiment agrimot_experiment.cpp)
target_link_libraries(agrimot-experiment PRIVATE
  agrimot_experiment_driver agrimot::io CLI11::CLI11 agrimot_warnings)
# The script is found next to the executable (copied there at build time), else in the sources.
set(plot_script "${CMAKE_CURRENT_SOURCE_DIR}/plot_results.py")
target_compile_definitions(agrimot-experiment PRIVATE AGRIMOT_PLOT_SCRIPT="${plot_script}")
add_custom_command(TARGET agrimot-experiment POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E copy_if_different "${plot_script}"
          "$<TARGET_FILE_DIR:agrimot-experiment>/plot_results.py"
  VERBATIM)
# A run is compute-bound (rendering, sphere fits): optimised in Debug builds too, so that a small
# run, and the tool tests, take seconds rather than minutes. Not instrumented by the sanitizers:
# the driver's code runs instrumented in agrimot_experiment_tests, and this largest unit of the
# project compiles in a fraction of the time without.
agrimot_optimize_in_debug(agrimot-experiment UNINSTRUMENTED)
