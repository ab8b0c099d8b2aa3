#include <catch2/catch.hpp>

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "../tool_runner.hpp"
#include "agrimot/io/dataset.hpp"
#include "small_sequence.hpp"

using agrimot::FrameRecord;
using agrimot::InvalidArgument;
using agrimot::ParseError;
using agrimot::io::SequenceFolder;
using agrimot::io::write_sequence_folder;
using agrimot::io::detail::read_text_file;
using agrimot::io::detail::write_text_file;
using agrimot::test::ScratchDir;
using agrimot::test::SmallSequence;
using Catch::Contains;

namespace {

/// A freshly written copy of SmallSequence, to break one file of.
class BrokenFolder {
 public:
  BrokenFolder() : scratch_("agrimot_dataset_errors"), dir_((scratch_ / "s").string()) {
    write_sequence_folder(dir_, SmallSequence());
  }

  std::string path(const std::string& file) const { return (scratch_ / ("s/" + file)).string(); }
  const std::string& dir() const { return dir_; }

  void edit_json(const std::string& file, const std::function<void(nlohmann::json&)>& edit) const {
    auto j = nlohmann::json::parse(read_text_file(path(file)));
    edit(j);
    write_text_file(path(file), j.dump(1));
  }

  /// Replaces the first `from` in `file` by `to`.
  void replace(const std::string& file, const std::string& from, const std::string& to) const {
    std::string text = read_text_file(path(file));
    const auto at = text.find(from);
    REQUIRE(at != std::string::npos);
    text.replace(at, from.size(), to);
    write_text_file(path(file), text);
  }

  /// The message of the ParseError that reading the folder and all its frames throws.
  std::string read_error() const {
    try {
      const SequenceFolder folder(dir_);
      for (std::size_t k = 0; k < folder.sequence().frames.size(); ++k) folder.frame(k);
    } catch (const ParseError& e) {
      return e.what();
    }
    FAIL("reading the folder succeeded");
    return "";
  }

 private:
  ScratchDir scratch_;
  std::string dir_;
};

/// SmallSequence with frame k's record changed by `edit`.
class EditedSequence : public SmallSequence {
 public:
  EditedSequence(std::size_t k, std::function<void(FrameRecord&)> edit)
      : k_(k), edit_(std::move(edit)) {}
  FrameRecord frame(std::size_t k) const override {
    FrameRecord r = SmallSequence::frame(k);
    if (k == k_) edit_(r);
    return r;
  }

 private:
  std::size_t k_;
  std::function<void(FrameRecord&)> edit_;
};

}  // namespace

TEST_CASE("malformed JSON names the file and the line", "[dataset][errors]") {
  const BrokenFolder f;
  f.replace("sequence.json", "\"frames\":", "\"frames\"");
  const std::string e = f.read_error();
  CHECK_THAT(e, Contains("sequence.json:5: frames: invalid JSON"));
}

TEST_CASE("a missing field is named with its JSON path", "[dataset][errors]") {
  const BrokenFolder f;
  f.edit_json("sequence.json", [](nlohmann::json& j) { j["frames"][1].erase("stamp"); });
  CHECK_THAT(f.read_error(), Contains("sequence.json: frames[1].stamp: missing"));
}

TEST_CASE("a sequence name that could reach outside an output folder is rejected",
          "[dataset][errors]") {
  const BrokenFolder f;
  for (const std::string& name :
       std::vector<std::string>{"", "/abs/path", "../../x", "a/b", "..", ".", "a\\b", "tab\there",
                                std::string(256, 'n')}) {
    INFO(name);
    f.edit_json("sequence.json", [&](nlohmann::json& j) { j["name"] = name; });
    CHECK_THAT(f.read_error(), Contains("sequence.json: name: must"));
  }
  // Any other name, spaces and non-ASCII letters included, names a file.
  for (const std::string& name :
       std::vector<std::string>{"plant 1", "tomat\u00e9", "...", std::string(255, 'n')}) {
    INFO(name);
    f.edit_json("sequence.json", [&](nlohmann::json& j) { j["name"] = name; });
    CHECK(SequenceFolder(f.dir()).sequence().name == name);
  }
}

TEST_CASE("a field of the wrong type is named with its JSON path", "[dataset][errors]") {
  const BrokenFolder f;
  f.edit_json("sequence.json", [](nlohmann::json& j) { j["frames"][2]["height_step"] = "3"; });
  CHECK_THAT(f.read_error(), Contains("sequence.json: frames[2].height_step: must be an integer"));
  f.edit_json("sequence.json", [](nlohmann::json& j) { j["frames"][2]["height_step"] = 3.0; });
  CHECK_THAT(f.read_error(), Contains("sequence.json: frames[2].height_step: must be an integer"));
  f.edit_json("sequence.json", [](nlohmann::json& j) { j["camera"]["fx"] = "680"; });
  CHECK_THAT(f.read_error(), Contains("sequence.json: camera.fx: must be a number"));
}

TEST_CASE("a 3 x 3 T_rob_cam is not a pose", "[dataset][errors]") {
  const BrokenFolder f;
  f.edit_json("sequence.json", [](nlohmann::json& j) {
    j["frames"][0]["T_rob_cam"] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  });
  CHECK_THAT(f.read_error(),
             Contains("sequence.json: frames[0].T_rob_cam: must be 4 rows of 4 numbers"));
  f.edit_json("sequence.json", [](nlohmann::json& j) {
    j["frames"][0]["T_rob_cam"] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, 0, 0}};
  });
  CHECK_THAT(f.read_error(),
             Contains("sequence.json: frames[0].T_rob_cam[0]: must be a row of 4 numbers"));
}

TEST_CASE("a non-rigid T_rob_cam is rejected", "[dataset][errors]") {
  const BrokenFolder f;
  SECTION("scaled") {
    // Scaling by 1 + 1e-5 makes R^T R - I = 2e-5 + 1e-10 on the diagonal, over the 1e-6 bound.
    f.edit_json("sequence.json", [](nlohmann::json& j) {
      j["frames"][1]["T_rob_cam"] = {
          {1.00001, 0, 0, 0}, {0, 1.00001, 0, 0}, {0, 0, 1.00001, 0}, {0, 0, 0, 1}};
    });
    CHECK_THAT(f.read_error(),
               Contains("sequence.json: frames[1].T_rob_cam: the rotation part is not "
                        "orthonormal"));
  }
  SECTION("a reflection") {
    f.edit_json("sequence.json", [](nlohmann::json& j) {
      j["frames"][1]["T_rob_cam"] = {{-1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
    });
    CHECK_THAT(f.read_error(), Contains("frames[1].T_rob_cam: the rotation part is a reflection"));
  }
  SECTION("a projective last row") {
    f.edit_json("sequence.json",
                [](nlohmann::json& j) { j["frames"][1]["T_rob_cam"][3][2] = 0.5; });
    CHECK_THAT(f.read_error(),
               Contains("sequence.json: frames[1].T_rob_cam: last row must be 0 0 0 1"));
  }
  SECTION("within tolerance") {
    // A rotation by 90 degrees about z printed with 7 digits: |R^T R - I| ~ 1e-7.
    f.edit_json("sequence.json", [](nlohmann::json& j) {
      j["frames"][1]["T_rob_cam"] = {
          {0.0000001, -1, 0, 0}, {1, 0.0000001, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
    });
    CHECK_NOTHROW(SequenceFolder(f.dir()));
  }
}

TEST_CASE("NaN and overflowing numbers name the file, line and field", "[dataset][errors]") {
  const BrokenFolder f;
  SECTION("NaN in a pose") {
    auto j = nlohmann::json::parse(read_text_file(f.path("sequence.json")));
    std::string text = j.dump(1);
    // Line by line: {, "T_rob_cam": [, [, first entry -> the first entry of frames[0]'s matrix.
    const auto at = text.find("\"T_rob_cam\"");
    REQUIRE(at != std::string::npos);
    const auto entry = text.find("[", text.find("[", at) + 1) + 1;
    const auto end = text.find(',', entry);
    text.replace(entry, end - entry, "NaN");
    write_text_file(f.path("sequence.json"), text);
    CHECK_THAT(f.read_error(), Contains("frames[0].T_rob_cam[0][0]: invalid JSON"));
  }
  SECTION("a box number beyond double") {
    f.replace("gt/000001.json", "[1.0,0.5,3.0,2.0]", "[1.0,0.5,3e999,2.0]");
    CHECK_THAT(f.read_error(), Contains("gt/000001.json:4: objects[0].box[2]: invalid JSON"));
  }
}

TEST_CASE("a mask whose size is not the image's is rejected", "[dataset][errors]") {
  const BrokenFolder f;
  f.edit_json("detections/000001.json", [](nlohmann::json& j) {
    j["detections"][1]["mask"]["size"] = {4, 4};
  });
  CHECK_THAT(f.read_error(),
             Contains("detections/000001.json: detections[1].mask.size: the mask is 4 x 4 (h x "
                      "w), the image_size 4 x 5"));
}

TEST_CASE("mask counts that do not cover the frame are rejected", "[dataset][errors]") {
  const BrokenFolder f;
  f.edit_json("detections/000005.json", [](nlohmann::json& j) {
    j["detections"][0]["mask"]["counts"] = {2, 3};
  });
  CHECK_THAT(f.read_error(),
             Contains("detections/000005.json: detections[0].mask.counts: counts add up to 5 "
                      "pixels, the 4 x 5 mask has 20"));
  f.edit_json("detections/000005.json",
              [](nlohmann::json& j) { j["detections"][0]["mask"]["counts"] = "0!"; });
  CHECK_THAT(f.read_error(), Contains("detections[0].mask.counts: COCO RLE: character '!'"));
}

TEST_CASE("an image size other than the camera's is rejected", "[dataset][errors]") {
  const BrokenFolder f;
  f.edit_json("detections/000002.json", [](nlohmann::json& j) { j["image_size"] = {4, 6}; });
  CHECK_THAT(f.read_error(),
             Contains("detections/000002.json: image_size: is 4 x 6 (h x w), the camera's 4 x 5"));
}

TEST_CASE("a cloud of another size than the camera's image is rejected", "[dataset][errors]") {
  const BrokenFolder f;
  agrimot::io::write_pcd(f.path("clouds/000002.pcd"), agrimot::PointCloud<float>(4, 5),
                         agrimot::io::PcdFormat::binary);
  CHECK_THAT(f.read_error(),
             Contains("clouds/000002.pcd: the cloud is 4 x 5 (WIDTH x HEIGHT), the camera's "
                      "image 5 x 4"));
}

TEST_CASE("missing frame files are named", "[dataset][errors]") {
  const BrokenFolder f;
  SECTION("detections") {
    std::filesystem::remove(f.path("detections/000002.json"));
    CHECK_THAT(f.read_error(),
               Contains("detections/000002.json: missing: the detections file of frame 2"));
  }
  SECTION("ground truth") {
    std::filesystem::remove(f.path("gt/000005.json"));
    CHECK_THAT(f.read_error(),
               Contains("gt/000005.json: missing: the ground truth file of frame 5"));
  }
  SECTION("cloud") {
    std::filesystem::remove(f.path("clouds/000001.pcd"));
    CHECK_THAT(f.read_error(), Contains("clouds/000001.pcd: missing: the cloud of frame 1"));
  }
  SECTION("sequence.json") {
    std::filesystem::remove(f.path("sequence.json"));
    CHECK_THAT(f.read_error(), Contains("sequence.json: cannot open the file"));
  }
}

TEST_CASE("frame files of another frame are rejected", "[dataset][errors]") {
  const BrokenFolder f;
  f.edit_json("gt/000002.json", [](nlohmann::json& j) { j["frame"] = 3; });
  CHECK_THAT(f.read_error(),
             Contains("gt/000002.json: frame: is 3, sequence.json lists it as frame 2"));
}

TEST_CASE("frame order is checked", "[dataset][errors]") {
  const BrokenFolder f;
  SECTION("decreasing index") {
    f.edit_json("sequence.json", [](nlohmann::json& j) { j["frames"][2]["index"] = 2; });
    CHECK_THAT(f.read_error(),
               Contains("sequence.json: frames[2].index: frame indices must increase strictly: 2 "
                        "follows 2"));
  }
  SECTION("decreasing stamp") {
    f.edit_json("sequence.json", [](nlohmann::json& j) { j["frames"][1]["stamp"] = 0.05; });
    CHECK_THAT(f.read_error(),
               Contains("sequence.json: frames[1].stamp: stamps must not decrease"));
  }
  SECTION("decreasing height step") {
    f.edit_json("sequence.json", [](nlohmann::json& j) { j["frames"][1]["height_step"] = 0; });
    CHECK_THAT(f.read_error(),
               Contains("sequence.json: frames[1].height_step: must be >= 1, is 0"));
  }
}

TEST_CASE("ground truth is checked", "[dataset][errors]") {
  const BrokenFolder f;
  SECTION("an id twice") {
    f.edit_json("gt/000001.json", [](nlohmann::json& j) { j["objects"][1]["id"] = 7; });
    CHECK_THAT(f.read_error(),
               Contains("gt/000001.json: objects[1].id: id 7 appears twice (also objects[0])"));
  }
  SECTION("a negative box width") {
    f.edit_json("gt/000001.json", [](nlohmann::json& j) { j["objects"][0]["box"][2] = -1; });
    CHECK_THAT(f.read_error(),
               Contains("gt/000001.json: objects[0].box: width and height must be >= 0"));
  }
  SECTION("a radius of 0") {
    f.edit_json("gt/000001.json", [](nlohmann::json& j) { j["objects"][0]["radius"] = 0; });
    CHECK_THAT(f.read_error(), Contains("gt/000001.json: objects[0].radius: must be a finite"));
  }
}

TEST_CASE("writing checks what the format cannot hold and names the file", "[dataset][errors]") {
  const ScratchDir scratch("agrimot_dataset_errors");
  const std::string dir = (scratch / "s").string();
  SECTION("a cloud of another size") {
    const EditedSequence source(1,
                                [](FrameRecord& r) { r.cloud = agrimot::PointCloud<float>(5, 3); });
    CHECK_THROWS_WITH(write_sequence_folder(dir, source),
                      Contains("clouds/000002.pcd: the cloud is 5 x 3"));
  }
  SECTION("a mask of another frame") {
    const EditedSequence source(2,
                                [](FrameRecord& r) { r.detections[1].mask = agrimot::Mask(4, 4); });
    CHECK_THROWS_WITH(write_sequence_folder(dir, source),
                      Contains("detections/000005.json: detections[1].mask.size: the mask's frame "
                               "is 4 x 4 (h x w), the image 4 x 5"));
  }
  SECTION("a non-rigid pose") {
    SmallSequence source;
    source.mutable_sequence().frames[2].T_rob_cam.linear() *= 2.0;
    CHECK_THROWS_WITH(write_sequence_folder(dir, source),
                      Contains("sequence.json: frames[2].T_rob_cam: the rotation part is not "
                               "orthonormal"));
    CHECK_FALSE(std::filesystem::exists(scratch / "s"));  // checked before anything is written
  }
  SECTION("an unwritable folder") {
    write_text_file((scratch / "file").string(), "");
    CHECK_THROWS_AS(write_sequence_folder((scratch / "file/s").string(), SmallSequence()),
                    agrimot::Error);
  }
}
