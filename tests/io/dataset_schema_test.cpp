#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "../tool_runner.hpp"
#include "agrimot/io/dataset.hpp"
#include "small_sequence.hpp"

using agrimot::io::detail::read_text_file;
using agrimot::test::ScratchDir;
using nlohmann::json;

namespace {

bool has_type(const json& value, const std::string& type) {
  if (type == "object") return value.is_object();
  if (type == "array") return value.is_array();
  if (type == "string") return value.is_string();
  if (type == "integer") return value.is_number_integer();
  if (type == "number") return value.is_number();
  if (type == "boolean") return value.is_boolean();
  return type == "null" && value.is_null();
}

/// The problems of `value` against the parts of JSON Schema the dataset schemas use: $ref into
/// $defs, type, required, properties, items, minItems and maxItems.
void check(const json& root, const json& schema, const json& value, const std::string& path,
           std::vector<std::string>& problems) {
  if (const auto ref = schema.find("$ref"); ref != schema.end()) {
    const std::string target = ref->get<std::string>();
    REQUIRE(target.rfind("#/$defs/", 0) == 0);
    check(root, root.at("$defs").at(target.substr(8)), value, path, problems);
  }
  if (const auto type = schema.find("type"); type != schema.end()) {
    bool ok = false;
    for (const auto& t : type->is_array() ? *type : json::array({*type})) {
      ok = ok || has_type(value, t.get<std::string>());
    }
    if (!ok) problems.push_back(path + ": not of type " + type->dump());
  }
  if (value.is_object()) {
    for (const auto& key : schema.value("required", json::array())) {
      if (!value.contains(key.get<std::string>())) {
        problems.push_back(path + ": lacks required " + key.get<std::string>());
      }
    }
    const json properties = schema.value("properties", json::object());
    for (const auto& [key, sub] : properties.items()) {
      if (value.contains(key)) check(root, sub, value.at(key), path + "." + key, problems);
    }
  }
  if (value.is_array()) {
    if (schema.contains("minItems") && value.size() < schema["minItems"].get<std::size_t>()) {
      problems.push_back(path + ": too few items");
    }
    if (schema.contains("maxItems") && value.size() > schema["maxItems"].get<std::size_t>()) {
      problems.push_back(path + ": too many items");
    }
    if (const auto items = schema.find("items"); items != schema.end()) {
      for (std::size_t i = 0; i < value.size(); ++i) {
        check(root, *items, value[i], path + "[" + std::to_string(i) + "]", problems);
      }
    }
  }
}

std::vector<std::string> problems(const json& schema, const json& value) {
  std::vector<std::string> out;
  check(schema, schema, value, "", out);
  return out;
}

json read_json(const std::string& path) { return json::parse(read_text_file(path)); }

json schema(const std::string& name) {
  const json s = read_json(std::string(AGRIMOT_SCHEMA_DIR) + "/" + name + ".schema.json");
  CHECK(s.at("$schema") == "https://json-schema.org/draft/2020-12/schema");
  return s;
}

}  // namespace

TEST_CASE("the written files carry what the schemas require", "[dataset][schema]") {
  const ScratchDir scratch("agrimot_dataset_schema");
  const std::string dir = (scratch / "s").string();
  agrimot::io::write_sequence_folder(dir, agrimot::test::SmallSequence());

  const json sequence = schema("sequence");
  const json detections = schema("image_detections");
  const json truth = schema("ground_truth");
  const json written = read_json(dir + "/sequence.json");
  CHECK(problems(sequence, written).empty());
  for (const char* stem : {"000001", "000002", "000005"}) {
    INFO(stem);
    CHECK(problems(detections, read_json(dir + "/detections/" + stem + ".json")).empty());
    CHECK(problems(truth, read_json(dir + "/gt/" + stem + ".json")).empty());
  }

  // The check itself sees a missing required field and a wrong type.
  json broken = written;
  broken["frames"][1].erase("T_rob_cam");
  broken["camera"]["width"] = 960.5;
  CHECK(problems(sequence, broken) ==
        std::vector<std::string>{".camera.width: not of type \"integer\"",
                                 ".frames[1]: lacks required T_rob_cam"});
}

TEST_CASE("every field the readers require is required by the schemas", "[dataset][schema]") {
  // A document holding exactly the schema's required fields reads without error.
  const json frame = {{"index", 1},
                      {"stamp", 0.0},
                      {"height_step", 1},
                      {"T_rob_cam", {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}}}};
  const json seq = {
      {"name", "p"},
      {"camera", {{"width", 2}, {"height", 1}, {"fx", 1}, {"fy", 1}, {"cx", 1}, {"cy", 0.5}}},
      {"frames", {frame}}};
  CHECK(problems(schema("sequence"), seq).empty());
  CHECK_NOTHROW(agrimot::io::sequence_description_from_json(seq));

  const json det = {{"frame", 1},
                    {"image_size", {1, 2}},
                    {"detections",
                     {{{"box", {0, 0, 1, 1}},
                       {"score", 0.5},
                       {"label", 0},
                       {"mask", {{"size", {1, 2}}, {"counts", "11"}}}}}}};
  CHECK(problems(schema("image_detections"), det).empty());
  CHECK(agrimot::io::image_detections_from_json(det).detections.at(0).mask(0, 1));

  const json gt = {{"frame", 1}, {"objects", {{{"id", 1}, {"box", {0, 0, 1, 1}}}}}};
  CHECK(problems(schema("ground_truth"), gt).empty());
  CHECK_NOTHROW(agrimot::io::ground_truth_from_json(gt));
}
