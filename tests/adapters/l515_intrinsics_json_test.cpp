#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "agrimot/l515/l515.hpp"

using agrimot::ParseError;
using agrimot::l515::DistortionModel;
using agrimot::l515::ForeignDistortion;
using agrimot::l515::Intrinsics;
using agrimot::l515::intrinsics_from_json;
using agrimot::l515::read_intrinsics_json;

namespace {

const std::string kWurConfig =
    std::string(AGRIMOT_TEST_DATA_DIR) + "/real/wur_tomato_depth/oak-d-s2-poe_conf.json";

/// The message of the ParseError that reading `text` throws.
std::string error_of(const std::string& text) {
  try {
    intrinsics_from_json(nlohmann::json::parse(text), "cam.json");
  } catch (const ParseError& e) {
    CHECK(e.file() == "cam.json");
    return e.what();
  }
  FAIL("no ParseError for " << text);
  return "";
}

}  // namespace

TEST_CASE("intrinsics JSON as SDK scripts write it", "[l515][json]") {
  const auto in = intrinsics_from_json(nlohmann::json::parse(R"({
      "width": 960, "height": 540, "ppx": 481.25, "ppy": 270.5, "fx": 680.125, "fy": 680.75,
      "model": "Brown Conrady", "coeffs": [0.1, -0.2, 0.001, 0.002, 0.05]})"));
  CHECK(in.width == 960);
  CHECK(in.height == 540);
  CHECK(in.ppx == 481.25);
  CHECK(in.ppy == 270.5);
  CHECK(in.fx == 680.125);
  CHECK(in.fy == 680.75);
  CHECK(in.model == DistortionModel::brown_conrady);
  CHECK(in.coeffs[4] == 0.05);
  CHECK(in.depth_scale == agrimot::l515::default_depth_scale);
}

TEST_CASE("the model is read by SDK name, pyrealsense2 name or rs2_distortion number",
          "[l515][json]") {
  const auto with_model = [](const std::string& model) {
    return intrinsics_from_json(nlohmann::json::parse(
                                    R"({"width": 4, "height": 3, "fx": 1, "fy": 1, "ppx": 2,
                                        "ppy": 1.5, "model": )" +
                                    model + "}"))
        .model;
  };
  CHECK(with_model(R"("Inverse Brown Conrady")") == DistortionModel::inverse_brown_conrady);
  CHECK(with_model(R"("distortion.inverse_brown_conrady")") ==
        DistortionModel::inverse_brown_conrady);
  CHECK(with_model(R"("RS2_DISTORTION_BROWN_CONRADY")") == DistortionModel::brown_conrady);
  CHECK(with_model(R"("none")") == DistortionModel::none);
  CHECK(with_model("4") == DistortionModel::brown_conrady);
  CHECK(with_model("0") == DistortionModel::none);
}

TEST_CASE("intrinsics JSON round-trips exactly", "[l515][json]") {
  Intrinsics in;
  in.fx = 680.1234567890123;
  in.fy = 1.0 / 3.0;
  in.ppx = 479.99999999999994;
  in.ppy = 270.5;
  in.model = DistortionModel::inverse_brown_conrady;
  in.coeffs = {0.1, -1e-17, 3.0 / 7.0, 0, -2.5};
  in.depth_scale = 0.001;
  const std::string path = "agrimot_l515_intrinsics_test.json";
  agrimot::l515::write_intrinsics_json(path, in);
  const auto back = read_intrinsics_json(path);
  std::remove(path.c_str());
  CHECK(back.width == in.width);
  CHECK(back.height == in.height);
  CHECK(back.fx == in.fx);
  CHECK(back.fy == in.fy);
  CHECK(back.ppx == in.ppx);
  CHECK(back.ppy == in.ppy);
  CHECK(back.model == in.model);
  CHECK(back.coeffs == in.coeffs);
  CHECK(back.depth_scale == in.depth_scale);
  // nlohmann's hooks: an Intrinsics inside a larger document.
  const nlohmann::json doc = {{"camera", in}};
  CHECK(doc.at("camera").at("model") == "Inverse Brown Conrady");
  CHECK(doc.at("camera").get<Intrinsics>().coeffs == in.coeffs);
}

TEST_CASE("malformed intrinsics JSON names the field", "[l515][json]") {
  const std::string base = R"("width": 4, "height": 3, "fy": 1, "ppx": 2, "ppy": 1.5)";
  CHECK_THAT(error_of("{" + base + "}"), Catch::Contains("/fx: missing"));
  CHECK_THAT(error_of("{" + base + R"(, "fx": "600"})"), Catch::Contains("/fx: expected a number"));
  CHECK_THAT(error_of("{" + base + R"(, "fx": -1})"), Catch::Contains("fx must be finite and > 0"));
  CHECK_THAT(error_of(R"({"width": 4.5, "height": 3, "fx": 1, "fy": 1, "ppx": 2, "ppy": 1})"),
             Catch::Contains("/width"));
  CHECK_THAT(error_of("{" + base + R"(, "fx": 1, "model": "Brown Conrady", "coeffs": [1, 2]})"),
             Catch::Contains("/coeffs"));
  CHECK_THAT(error_of("{" + base + R"(, "fx": 1, "model": "Brown Conrady",
                      "coeffs": [1, 2, 3, 4, "x"]})"),
             Catch::Contains("/coeffs/4"));
  CHECK_THAT(error_of("{" + base + R"(, "fx": 1, "model": "Kannala Brandt4"})"),
             Catch::Contains("/model") && Catch::Contains("Kannala Brandt4"));
  CHECK_THAT(error_of("{" + base + R"(, "fx": 1, "model": 1})"), Catch::Contains("/model"));
  CHECK_THAT(error_of("{" + base + R"(, "fx": 1, "coeffs": [0.1, 0, 0, 0, 0]})"),
             Catch::Contains("/model: missing"));
  CHECK_THAT(error_of("[1, 2]"), Catch::Contains("not an object"));

  const std::string path = "agrimot_l515_bad.json";
  std::ofstream(path) << R"({"width": 4, "height": )";
  CHECK_THROWS_AS(read_intrinsics_json(path), ParseError);
  std::remove(path.c_str());
  CHECK_THROWS_AS(read_intrinsics_json("/nonexistent/cam.json"), ParseError);
  CHECK_THROWS_WITH(read_intrinsics_json(kWurConfig, "/depth_int"),
                    Catch::Contains("/depth_int: missing"));
}

TEST_CASE("an OAK-D config's color_int block reads as a pinhole on request", "[l515][json]") {
  // Its 14 DepthAI coefficients belong to no SDK model: refused unless explicitly ignored.
  CHECK_THROWS_WITH(read_intrinsics_json(kWurConfig, "/color_int"),
                    Catch::Contains("/color_int/coefs"));
  const auto in = read_intrinsics_json(kWurConfig, "/color_int", ForeignDistortion::ignore);
  // The values the folder's README lists.
  CHECK(in.width == 3840);
  CHECK(in.height == 2160);
  CHECK(in.fx == 3090.780029296875);
  CHECK(in.fy == 3090.780029296875);
  CHECK(in.ppx == 1883.66943359375);
  CHECK(in.ppy == 1066.80712890625);
  CHECK(in.model == DistortionModel::none);
}

TEST_CASE("read_intrinsics_json: nlohmann and stream failures come out as ParseError",
          "[l515][json]") {
  const std::string good =
      R"({"width": 4, "height": 3, "fx": 1, "fy": 1, "ppx": 2, "ppy": 1.5, "cams": [{}]})";
  const auto error_of_text = [](const std::string& text, const std::string& pointer) {
    try {
      agrimot::l515::parse_intrinsics_json(text, "cam.json", pointer);
    } catch (const ParseError& e) {
      CHECK(e.file() == "cam.json");
      return std::string(e.what());
    }
    return std::string("no ParseError");
  };
  CHECK(agrimot::l515::parse_intrinsics_json(good, "cam.json").ppy == 1.5);
  // A number beyond double is nlohmann's out_of_range, not its parse_error.
  CHECK_THAT(error_of_text(R"({"width": 4, "height": 3, "fx": 1e400})", ""),
             Catch::StartsWith("cam.json: not JSON:") && Catch::Contains("1e400"));
  // A syntax error names its line.
  CHECK_THAT(error_of_text("{\n\"width\": 4,\n]", ""), Catch::StartsWith("cam.json:3: not JSON:"));
  // Array indices out of range, beyond size_t, or "-" (one past the end) name no value.
  for (const char* pointer : {"/cams/1", "/cams/99999999999999999999", "/cams/-", "/fx/0"}) {
    CHECK_THAT(error_of_text(good, pointer), Catch::Contains(std::string(pointer) + ": missing"));
  }
  // A folder opens as a file on POSIX systems and reads as nothing.
  const std::string folder = "agrimot_l515_folder.json";
  std::filesystem::create_directories(folder);
  CHECK_THROWS_WITH(read_intrinsics_json(folder),
                    Catch::Contains(folder + ": is a folder, not a JSON file"));
  std::filesystem::remove(folder);
}
