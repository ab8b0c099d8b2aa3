// The agrimot-eval command-line tool: its JSON on the real MOT15 data and its exit code on bad
// files. AGRIMOT_EVAL_EXE is the tool's path, set by the build.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "../tool_runner.hpp"

using agrimot::test::run_command;
using agrimot::test::ScratchDir;

namespace {

const std::string data_dir = std::string(AGRIMOT_TEST_DATA_DIR) + "/mot-real";

/// Runs agrimot-eval with `args` and returns its exit code.
int run_tool(const std::string& args, const ScratchDir& scratch) {
  return run_command(AGRIMOT_EVAL_EXE, args, scratch).exit_code;
}

nlohmann::json read_json(const std::filesystem::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}

}  // namespace

TEST_CASE("agrimot-eval prints TrackEval's metrics for every sequence", "[eval][cli]") {
  ScratchDir dir("agrimot_eval_cli");
  const std::filesystem::path out = dir / "metrics.json";
  REQUIRE(run_tool("--gt-dir " + data_dir + " --tracker-dir " + data_dir + " --out " + out.string(),
                   dir) == 0);
  const nlohmann::json j = read_json(out);
  const nlohmann::json& campus = j.at("sequences").at("TUD-Campus");
  CHECK(campus.at("HOTA").get<double>() == Approx(0.391397438).margin(5e-10));
  CHECK(campus.at("DetA").get<double>() == Approx(0.418047030).margin(5e-10));
  CHECK(campus.at("AssA").get<double>() == Approx(0.369120681).margin(5e-10));
  CHECK(campus.at("LocA").get<double>() == Approx(0.770052227).margin(5e-10));
  CHECK(campus.at("MOTA").get<double>() == Approx(0.526462396).margin(5e-10));
  CHECK(campus.at("MOTP").get<double>() == Approx(0.722798915).margin(5e-10));
  CHECK(campus.at("IDF1").get<double>() == Approx(0.557659208).margin(5e-10));
  CHECK(campus.at("IDSW").is_number_integer());
  CHECK(campus.at("IDSW").get<int>() == 7);
  CHECK(campus.at("HOTA_alpha").size() == 19);
  CHECK(j.at("sequences").size() == 2);
  const nlohmann::json& combined = j.at("combined");
  CHECK(combined.at("HOTA").get<double>() == Approx(0.3999570912884786).margin(1e-12));
  CHECK(combined.at("IDTP").get<int>() == 776);
  for (const char* key :
       {"HOTA",    "DetA",    "AssA", "LocA",       "DetRe",     "DetPr", "AssRe", "AssPr",
        "HOTA(0)", "LocA(0)", "OWTA", "MOTA",       "MOTP",      "MODA",  "IDSW",  "FP",
        "FN",      "MT",      "PT",   "ML",         "Frag",      "IDF1",  "IDP",   "IDR",
        "IDTP",    "IDFP",    "IDFN", "DetA_alpha", "AssA_alpha"}) {
    INFO(key);
    CHECK(combined.contains(key));
  }
}

TEST_CASE("agrimot-eval names a single pair after the tracker file's folder", "[eval][cli]") {
  ScratchDir dir("agrimot_eval_cli");
  const std::filesystem::path out = dir / "one.json";
  const std::string seq = data_dir + "/TUD-Stadtmitte/";
  REQUIRE(run_tool("--gt " + seq + "gt.txt --tracker " + seq + "tracker.txt --out " + out.string(),
                   dir) == 0);
  const nlohmann::json j = read_json(out);
  REQUIRE(j.at("sequences").contains("TUD-Stadtmitte"));
  CHECK(j.at("sequences").at("TUD-Stadtmitte").at("IDSW").get<int>() == 7);
  CHECK(j.at("combined").at("HOTA") == j.at("sequences").at("TUD-Stadtmitte").at("HOTA"));
}

TEST_CASE("agrimot-eval exits with 2 on a malformed or missing file", "[eval][cli]") {
  ScratchDir dir("agrimot_eval_cli");
  const std::filesystem::path bad = dir / "tracker.txt";
  std::ofstream(bad) << "1,1,10,10,5,5,1,-1,-1,-1\n1,1,20,20,5,5,1,-1,-1,-1\n";
  const std::string gt = data_dir + "/TUD-Campus/gt.txt";
  const auto malformed =
      run_command(AGRIMOT_EVAL_EXE, "--gt " + gt + " --tracker " + bad.string(), dir);
  CHECK(malformed.exit_code == 2);
  // The message names the file and the line of the repeated id.
  CHECK(malformed.error_output.find(bad.string() + ":2:") != std::string::npos);
  CHECK(run_tool("--gt " + gt + " --tracker " + (dir / "missing.txt").string(), dir) == 2);
}
