#include <catch2/catch.hpp>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "../tool_runner.hpp"
#include "agrimot/io/dataset.hpp"
#include "agrimot/io/detection_frame_json.hpp"
#include "agrimot/io/image_detections_json.hpp"
#include "agrimot/io/limits.hpp"
#include "agrimot/io/sequence_json.hpp"
#include "small_sequence.hpp"

using agrimot::ParseError;
using agrimot::io::Limits;
using Catch::Contains;

namespace {

/// The message of the ParseError `read` throws; fails the test when it throws nothing else.
template <class Read>
std::string parse_error_of(Read&& read) {
  try {
    read();
  } catch (const ParseError& e) {
    return e.what();
  }
  FAIL("no ParseError");
  return "";
}

/// A detections file of an h x w image holding `masks` detections, each with box [0, 0, w, h]
/// and a mask whose one true pixel is its first (COCO counts [0, 1, h*w - 1]).
std::string detections_text(std::uint64_t h, std::uint64_t w, int masks) {
  std::string list;
  for (int i = 0; i < masks; ++i) {
    list += std::string(i > 0 ? ", " : "") + R"({"box": [0, 0, )" + std::to_string(w) + ", " +
            std::to_string(h) + R"(], "score": 0.5, "label": 1, "mask": {"size": [)" +
            std::to_string(h) + ", " + std::to_string(w) + R"(], "counts": [0, 1, )" +
            std::to_string(h * w - 1) + "]}}";
  }
  return R"({"frame": 1, "image_size": [)" + std::to_string(h) + ", " + std::to_string(w) +
         R"(], "detections": [)" + list + "]}";
}

}  // namespace

TEST_CASE("an image_size of 65536 x 65536 is a ParseError before any mask is decoded",
          "[io][limits]") {
  // A 200-byte file whose mask covers 2^32 pixels: decoded first, it took 4 GiB.
  const std::string text = R"({"frame": 1, "image_size": [65536, 65536], "detections": [)"
                           R"({"box": [0, 0, 1, 1], "score": 1, "label": 0, "mask": )"
                           R"({"size": [65536, 65536], "counts": [0, 4294967295, 1]}}]})";
  CHECK_THAT(parse_error_of([&] { agrimot::io::parse_image_detections_json(text, "big.json"); }),
             Contains("big.json: image_size: 65536 x 65536 = 4294967296 pixels exceed") &&
                 Contains("Limits::max_image_pixels"));
  // At the limit (2^26 pixels: 8192 x 8192) a file reads.
  CHECK(agrimot::io::parse_image_detections_json(detections_text(8192, 8192, 0), "limit.json")
            .image_width == 8192);
}

TEST_CASE("an image_size other than the expected one is a ParseError before masks decode",
          "[io][limits]") {
  CHECK_THAT(parse_error_of([&] {
               agrimot::io::parse_image_detections_json(detections_text(4, 6, 1), "d.json",
                                                        agrimot::io::ImageSize{4, 5});
             }),
             Contains("d.json: image_size: is 4 x 6 (h x w), the camera's 4 x 5"));
}

TEST_CASE("masks beyond Limits::max_mask_pixels in one detections file are a ParseError",
          "[io][limits]") {
  // Each mask's box covers the 8192 x 8192 image, so each is stored for 2^26 pixels: four fill
  // the 2^28 of the limit, a fifth exceeds it, and the file is rejected before any is decoded
  // (which is what lets this test run in a moment).
  static_assert(Limits::max_mask_pixels == 4 * Limits::max_image_pixels);
  CHECK_THAT(parse_error_of([&] {
               agrimot::io::parse_image_detections_json(detections_text(8192, 8192, 5),
                                                        "five.json");
             }),
             Contains("five.json: detections[4].mask.counts: the masks up to this one are stored "
                      "for 335544320 pixels, beyond the reader's limit of 268435456") &&
                 Contains("Limits::max_mask_pixels"));
}

TEST_CASE("a label of 2^31 in a detection frame is a ParseError, not a truncated int",
          "[io][limits]") {
  const auto line = [](const std::string& label) {
    return R"({"frame": 1, "stamp": 0, "detections": [{"mean": [0, 0, 1], )"
           R"("cov": [1, 0, 0, 0, 1, 0, 0, 0, 1], "label": )" +
           label + "}]}";
  };
  CHECK(agrimot::io::parse_detection_frame(line("2147483647"), "in.ndjson", 3)
            .detections.at(0)
            .label == 2147483647);
  for (const char* label : {"2147483648", "-2147483649", "18446744073709551615"}) {
    CHECK_THAT(parse_error_of([&] { agrimot::io::parse_detection_frame(line(label), "in", 3); }),
               Contains("in:3: detections[0].label: must be an integer in [-2147483648, "
                        "2147483647], is ") &&
                   Contains(label));
  }
}

TEST_CASE("a frame beyond int64 or an infinite number in a detection frame is rejected",
          "[io][limits]") {
  CHECK_THAT(parse_error_of([] {
               agrimot::io::parse_detection_frame(
                   R"({"frame": 9223372036854775808, "stamp": 0, "detections": []})", "f", 1);
             }),
             Contains("f:1: frame: must be an integer in"));
  // Text cannot hold infinity (nlohmann rejects 1e999), a JSON value built in memory can.
  CHECK_THAT(parse_error_of([] {
               agrimot::io::parse_detection_frame(
                   R"({"frame": 1, "stamp": 1e999, "detections": []})", "f", 2);
             }),
             Contains("f:2: invalid JSON"));
  const double inf = std::numeric_limits<double>::infinity();
  const nlohmann::json detection = {{"mean", {0, 0, 1}}, {"cov", {1, 0, 0, 0, 1, 0, 0, 0, 1}}};
  const auto with = [&](const char* key, const nlohmann::json& value) {
    nlohmann::json d = detection;
    d[key] = value;
    return nlohmann::json{{"frame", 1}, {"stamp", 0}, {"detections", {d}}};
  };
  for (const auto& [frame, field] : std::vector<std::pair<nlohmann::json, std::string>>{
           {{{"frame", 1}, {"stamp", inf}, {"detections", nlohmann::json::array()}}, "stamp"},
           {with("mean", {0, -inf, 1}), "detections[0].mean[1]"},
           {with("cov", {1, 0, 0, 0, inf, 0, 0, 0, 1}), "detections[0].cov[4]"},
           {with("score", inf), "detections[0].score"},
           {with("box", {0, 0, inf, 1}), "detections[0].box[2]"}}) {
    CHECK_THROWS_WITH(agrimot::io::detection_frame_from_json(frame),
                      field + ": must be a finite number");
  }
}

TEST_CASE("a camera of 65536 x 65536 in sequence.json is a ParseError", "[io][limits]") {
  const auto text = [](int width, int height) {
    return R"({"name": "s", "camera": {"width": )" + std::to_string(width) + R"(, "height": )" +
           std::to_string(height) + R"(, "fx": 1, "fy": 1, "cx": 0, "cy": 0}, "frames": []})";
  };
  CHECK(agrimot::io::parse_sequence_json(text(8192, 8192), "s.json").camera.width == 8192);
  CHECK_THAT(
      parse_error_of([&] { agrimot::io::parse_sequence_json(text(65536, 65536), "s.json"); }),
      Contains("s.json: camera: 65536 x 65536 = 4294967296 pixels exceed") &&
          Contains("Limits::max_image_pixels"));
}

TEST_CASE("a folder where sequence.json should be is a ParseError naming it", "[io][limits]") {
  const agrimot::test::ScratchDir scratch("agrimot_reader_limits_folder");
  const std::string file = (scratch / "sequence.json").string();
  std::filesystem::create_directories(file);
  CHECK_THAT(parse_error_of([&] { agrimot::io::SequenceFolder folder(scratch.path().string()); }),
             Contains(file + ": is a folder, not a file"));
}

TEST_CASE("SequenceFolder::files(k) out of range is InvalidArgument, not std::out_of_range",
          "[io][limits]") {
  const agrimot::test::ScratchDir scratch("agrimot_reader_limits_files");
  const std::string dir = (scratch / "s").string();
  agrimot::io::write_sequence_folder(dir, agrimot::test::SmallSequence());
  const agrimot::io::SequenceFolder folder(dir);
  CHECK(folder.files(2).cloud == "clouds/000005.pcd");  // SmallSequence's frames are 1, 2, 5
  CHECK_THROWS_AS(folder.files(3), agrimot::InvalidArgument);
}
