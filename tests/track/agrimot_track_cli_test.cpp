// The agrimot-track tool: world model JSON and MOT output for a small input worked out by hand,
// stdin input, options, and bad lines. AGRIMOT_TRACK_EXE is the tool's path, set by the build.
#include <catch2/catch.hpp>

#include <fstream>
#include <nlohmann/json.hpp>

#include "../tool_runner.hpp"

using agrimot::test::read_text;
using agrimot::test::run_command;
using agrimot::test::ScratchDir;

namespace {

const char* const kFruit =
    R"("mean": [0.1, 0.6, 1.0], "cov": [1e-4, 0, 0, 0, 1e-4, 0, 0, 0, 1e-4], "label": 0, )"
    R"("box": [10, 20, 30, 40], "score": 0.8)";

/// Three frames: the fruit on frames 1 and 2, nothing on frame 3; a second object only on
/// frame 2 (seen once: never confirmed with n_init = 1).
std::string three_frames() {
  return std::string(R"({"frame": 1, "stamp": 0.0, "detections": [{)") + kFruit + "}]}\n" +
         R"({"frame": 2, "stamp": 0.5, "detections": [{)" + kFruit +
         R"(}, {"mean": [-0.1, 0.6, 1.2], "cov": [1e-4, 0, 0, 0, 1e-4, 0, 0, 0, 1e-4]}]})" + "\n" +
         "\n" + R"({"frame": 3, "stamp": 1.0, "detections": []})" + "\n";
}

void write_file(const std::filesystem::path& file, const std::string& text) {
  std::ofstream(file) << text;
}

}  // namespace

TEST_CASE("agrimot-track writes the world model and the MOT file of a hand-worked input") {
  ScratchDir dir("agrimot_track_cli");
  write_file(dir / "in.ndjson", three_frames());
  const auto result =
      run_command(AGRIMOT_TRACK_EXE,
                  (dir / "in.ndjson").string() + " --n-init 1 --out " + (dir / "wm.json").string() +
                      " --mot " + (dir / "mot.txt").string(),
                  dir);
  REQUIRE(result.exit_code == 0);
  const auto wm = nlohmann::json::parse(read_text(dir / "wm.json"));
  // Track 2 (frame 2 only) was tentative and missed frame 3: removed. Track 1 remains.
  REQUIRE(wm.at("tracks").size() == 1);
  const auto& t = wm["tracks"][0];
  CHECK(t.at("id") == 1);
  CHECK(t.at("status") == "confirmed");
  CHECK(t.at("hits") == 2);
  CHECK(t.at("label") == 0);
  CHECK(t.at("box") == nlohmann::json({10, 20, 30, 40}));
  CHECK(t.at("mean")[0].get<double>() == Approx(0.1).epsilon(1e-15));
  // Paper preset: P = 1e-4 at birth, +1e-3 predict, fused with 1e-4, then +1e-3 on frame 3.
  const double fused = 1.0 / (1.0 / 1.1e-3 + 1.0 / 1e-4) + 1e-3;
  CHECK(t.at("cov")[0].get<double>() == Approx(fused).epsilon(1e-12));
  CHECK(t.at("cov")[1].get<double>() == 0.0);
  // Only frame 2 has a confirmed track associated (the fruit, just confirmed).
  CHECK(read_text(dir / "mot.txt") == "2,1,10,20,30,40,0.8,-1,-1,-1\n");
}

TEST_CASE("agrimot-track reads stdin and honours --n-init and --preset") {
  ScratchDir dir("agrimot_track_cli");
  write_file(dir / "in.ndjson", three_frames());
  const auto result =
      run_command(AGRIMOT_TRACK_EXE,
                  "- --preset recommended --n-init 0 --cost innovation < " +
                      (dir / "in.ndjson").string() + " > " + (dir / "wm.json").string(),
                  dir);
  REQUIRE(result.exit_code == 0);
  const auto wm = nlohmann::json::parse(read_text(dir / "wm.json"));
  // n_init = 0: both objects are confirmed at birth and kept.
  REQUIRE(wm.at("tracks").size() == 2);
  CHECK(wm["tracks"][1].at("status") == "confirmed");
  CHECK(wm["tracks"][1].at("label") == 0);
  CHECK(wm["tracks"][1].at("box") == nlohmann::json({0, 0, 0, 0}));
}

TEST_CASE("agrimot-track names the bad line, exits with 2 and writes nothing") {
  ScratchDir dir("agrimot_track_cli");
  const std::string good = three_frames();
  struct Case {
    std::string third_line;
    std::string message;
  };
  const Case cases[] = {
      {"{\"frame\": 3, \"stamp\": 1.0, \"detections\": [", "invalid JSON"},
      {"{\"frame\": 3, \"stamp\": \"soon\", \"detections\": []}", "stamp"},
      {"{\"frame\": 3, \"stamp\": 1.0, \"detections\": [{\"mean\": [0, 0]}]}",
       "detections[0].mean"},
      {"{\"frame\": 3, \"stamp\": 1.0, \"detections\": [{\"mean\": [0, 0, 1], \"cov\": "
       "[1, 0, 0, 0, -1, 0, 0, 0, 1]}]}",
       "positive definite"},
      {"{\"frame\": 2, \"stamp\": 1.0, \"detections\": []}", "frame must"},
      {"{\"frame\": 3, \"stamp\": 0.1, \"detections\": []}", "earlier"},
  };
  for (const auto& c : cases) {
    CAPTURE(c.third_line);
    const std::string first_two = good.substr(0, good.find("\n\n") + 1);
    write_file(dir / "in.ndjson", first_two + c.third_line + "\n");
    const auto out = dir / "wm.json";
    const auto mot = dir / "mot.txt";
    const auto result = run_command(
        AGRIMOT_TRACK_EXE,
        (dir / "in.ndjson").string() + " --out " + out.string() + " --mot " + mot.string(), dir);
    CHECK(result.exit_code == 2);
    CHECK(result.error_output.find("in.ndjson:3:") != std::string::npos);
    CHECK(result.error_output.find(c.message) != std::string::npos);
    CHECK_FALSE(std::filesystem::exists(out));
    CHECK_FALSE(std::filesystem::exists(mot));
  }
}

TEST_CASE("agrimot-track reports a missing input file with exit code 2") {
  ScratchDir dir("agrimot_track_cli");
  const auto result = run_command(AGRIMOT_TRACK_EXE, (dir / "absent.ndjson").string(), dir);
  CHECK(result.exit_code == 2);
  CHECK(result.error_output.find("cannot open") != std::string::npos);
}
