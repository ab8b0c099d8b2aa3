# agrimot::io — the file formats: dataset folders (sequence JSON, organized PCD clouds, detection
# JSON with COCO RLE masks, ground truth), MOTChallenge txt, PLY world models. Needs nlohmann_json.
if(NOT TARGET nlohmann_json::nlohmann_json)
  find_package(nlohmann_json 3.10 REQUIRED)
endif()

agrimot_component_target(io)
target_link_libraries(agrimot_io INTERFACE agrimot nlohmann_json::nlohmann_json)
