// agrimot-experiment and agrimot-sim: the files and JSON shapes a tiny run writes, the exit code on
// bad input, and a dataset written by agrimot-sim giving the in-memory run's Table 3.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "../tool_runner.hpp"

using agrimot::test::read_text;
using agrimot::test::run_command;
using agrimot::test::ScratchDir;

namespace {

nlohmann::json read_json(const std::filesystem::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}

const std::string tiny = "--plants 1 --heights 2 --viewpoints 2 --no-figures";

}  // namespace

TEST_CASE("agrimot-experiment writes results.json with the documented shape", "[experiment][cli]") {
  ScratchDir dir("agrimot_experiment_cli");
  const auto out = dir / "results";
  const auto r = run_command(AGRIMOT_EXPERIMENT_EXE, tiny + " --out " + out.string(), dir);
  INFO(r.error_output);
  REQUIRE(r.exit_code == 0);
  CHECK(r.error_output.find("Table 1") != std::string::npos);
  const nlohmann::json j = read_json(out / "results.json");
  const nlohmann::json& config = j.at("config");
  CHECK(config.at("seed") == 1);
  CHECK(config.at("plants") == 1);
  CHECK(config.at("heights") == 2);
  CHECK(config.at("detector") == "calibrated");
  CHECK(config.at("dataset").is_null());
  CHECK(config.at("presets").size() == 2);
  CHECK(config.at("confidences") == nlohmann::json({0.5, 0.7}));
  CHECK(config.at("n_init") == nlohmann::json({0, 1}));
  CHECK(config.at("localisation_gate_m") == 0.05);

  REQUIRE(j.at("table1").size() == 2);  // one row per confidence
  for (const auto& row : j.at("table1")) {
    for (const char* key : {"confidence", "precision", "recall"}) CHECK(row.contains(key));
  }
  REQUIRE(j.at("table2").size() == 4);  // 2 confidences x 2 height steps
  for (const auto& row : j.at("table2")) {
    for (const char* key : {"confidence", "height_step", "RD", "NSF"}) CHECK(row.contains(key));
  }
  REQUIRE(j.at("figure7").size() == 4);
  REQUIRE(j.at("table3").size() == 16);  // 2 presets x 2 confidences x 2 n_init x 2 height steps
  for (const auto& row : j.at("table3")) {
    for (const char* key : {"preset", "confidence", "n_init", "height_step", "MAPE", "MPE", "HOTA",
                            "DetA", "AssA", "LocErr_mm"}) {
      CHECK(row.contains(key));
    }
    CHECK(row.at("height_step") >= 1);
    CHECK(row.at("height_step") <= 2);
    CHECK(row.at("HOTA").get<double>() >= 0);
    CHECK(row.at("HOTA").get<double>() <= 100);
  }
  CHECK(std::filesystem::exists(out / "results.md"));
  CHECK(std::filesystem::exists(out / "gt" / "plant_01" / "gt.txt"));
  CHECK(std::filesystem::exists(out / "mot" / "paper" / "c0.5_n0" / "plant_01.txt"));
  CHECK(std::filesystem::exists(out / "mot" / "recommended" / "c0.7_n1" / "plant_01.txt"));
  CHECK(std::filesystem::exists(out / "world_models" / "paper" / "c0.7_n1" / "plant_01.json"));
  CHECK(std::filesystem::exists(out / "ply" / "plant_01_paper_c0.7_n1.ply"));
  CHECK(std::filesystem::exists(out / "ply" / "plant_01_recommended_c0.7_n1.ply"));
  const nlohmann::json fig8 = read_json(out / "figure8_plant_01.json");
  CHECK(fig8.at("runs").size() == 2);
  CHECK_FALSE(fig8.at("points_xz").empty());
  CHECK_FALSE(std::filesystem::exists(dir / "results.partial"));
}

TEST_CASE("agrimot-experiment exits with 2 and a message on a bad dataset", "[experiment][cli]") {
  ScratchDir dir("agrimot_experiment_cli");
  const auto missing = dir / "no-such-dataset";
  const auto r =
      run_command(AGRIMOT_EXPERIMENT_EXE,
                  "--dataset " + missing.string() + " --out " + (dir / "r").string(), dir);
  CHECK(r.exit_code == 2);
  CHECK(r.error_output.find(missing.string()) != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(dir / "r"));

  std::filesystem::create_directories(dir / "empty");
  CHECK(run_command(AGRIMOT_EXPERIMENT_EXE,
                    "--dataset " + (dir / "empty").string() + " --out " + (dir / "r").string(), dir)
            .exit_code == 2);
  // An --out that is some other folder is never replaced.
  std::filesystem::create_directories(dir / "mine");
  std::ofstream(dir / "mine" / "notes.txt") << "keep";
  CHECK(run_command(AGRIMOT_EXPERIMENT_EXE, tiny + " --out " + (dir / "mine").string(), dir)
            .exit_code == 2);
  CHECK(read_text(dir / "mine" / "notes.txt") == "keep");
}

TEST_CASE("A dataset written by agrimot-sim gives the in-memory run's tables",
          "[experiment][cli]") {
  ScratchDir dir("agrimot_experiment_cli");
  const auto data = dir / "dataset";
  const auto sim = run_command(AGRIMOT_SIM_EXE,
                               "--plants 1 --heights 2 --viewpoints 2 --out " + data.string(), dir);
  INFO(sim.error_output);
  REQUIRE(sim.exit_code == 0);
  CHECK(std::filesystem::exists(data / "plant_01" / "sequence.json"));
  const auto from_disk = run_command(
      AGRIMOT_EXPERIMENT_EXE,
      "--dataset " + data.string() + " --no-figures --out " + (dir / "disk").string(), dir);
  INFO(from_disk.error_output);
  REQUIRE(from_disk.exit_code == 0);
  REQUIRE(run_command(AGRIMOT_EXPERIMENT_EXE, tiny + " --out " + (dir / "memory").string(), dir)
              .exit_code == 0);
  const nlohmann::json disk = read_json(dir / "disk" / "results.json");
  const nlohmann::json memory = read_json(dir / "memory" / "results.json");
  CHECK(disk.at("config").at("dataset") == data.string());
  for (const char* table : {"table1", "table2", "table3", "figure7"}) {
    INFO(table);
    CHECK(disk.at(table) == memory.at(table));
  }
}
