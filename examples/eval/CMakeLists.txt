# agrimot-eval: HOTA / CLEAR-MOT / IDF1 of MOTChallenge files, as JSON.
add_executable(agrimot-eval agrimot_eval.cpp)
target_link_libraries(agrimot-eval PRIVATE agrimot::io CLI11::CLI11 agrimot_warnings)
