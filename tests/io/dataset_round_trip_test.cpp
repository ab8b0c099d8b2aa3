#include <catch2/catch.hpp>

#include <cmath>
#include <cstddef>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "../same_bits.hpp"
#include "../tool_runner.hpp"
#include "agrimot/io/dataset.hpp"
#include "agrimot/io/mot_txt.hpp"
#include "small_sequence.hpp"

using agrimot::FrameRecord;
using agrimot::Sequence;
using agrimot::io::GroundTruth;
using agrimot::io::list_sequence_folders;
using agrimot::io::SequenceFolder;
using agrimot::io::write_sequence_folder;
using agrimot::test::ScratchDir;
using agrimot::test::SmallSequence;

namespace {

using agrimot::test::same_bits;

void check_same_sequence(const Sequence& a, const Sequence& b) {
  CHECK(a.name == b.name);
  CHECK(a.camera.width == b.camera.width);
  CHECK(a.camera.height == b.camera.height);
  CHECK(a.camera.fx == b.camera.fx);
  CHECK(a.camera.fy == b.camera.fy);
  CHECK(a.camera.cx == b.camera.cx);
  CHECK(a.camera.cy == b.camera.cy);
  REQUIRE(a.frames.size() == b.frames.size());
  for (std::size_t k = 0; k < a.frames.size(); ++k) {
    CHECK(a.frames[k].index == b.frames[k].index);
    CHECK(a.frames[k].stamp == b.frames[k].stamp);
    CHECK(a.frames[k].height_step == b.frames[k].height_step);
    CHECK(a.frames[k].T_rob_cam.matrix() == b.frames[k].T_rob_cam.matrix());
  }
}

void check_same_frame(const FrameRecord& a, const FrameRecord& b) {
  REQUIRE(a.cloud.width() == b.cloud.width());
  REQUIRE(a.cloud.height() == b.cloud.height());
  std::size_t nans = 0;
  for (std::size_t i = 0; i < 3 * a.cloud.size(); ++i) {
    CHECK(same_bits(a.cloud.data()[i], b.cloud.data()[i]));
    nans += std::isnan(a.cloud.data()[i]) ? 1 : 0;
  }
  CHECK(nans > 0);  // the sample has holes to preserve

  REQUIRE(a.detections.size() == b.detections.size());
  for (std::size_t i = 0; i < a.detections.size(); ++i) {
    const auto& p = a.detections[i];
    const auto& q = b.detections[i];
    CHECK(p.box.x == q.box.x);
    CHECK(p.box.y == q.box.y);
    CHECK(p.box.w == q.box.w);
    CHECK(p.box.h == q.box.h);
    CHECK(p.score == q.score);
    CHECK(p.label == q.label);
    CHECK(p.mask.frame_height() == q.mask.frame_height());
    CHECK(p.mask.frame_width() == q.mask.frame_width());
    for (int row = 0; row < p.mask.frame_height(); ++row) {
      for (int col = 0; col < p.mask.frame_width(); ++col)
        CHECK(p.mask(row, col) == q.mask(row, col));
    }
  }

  REQUIRE(a.truth.size() == b.truth.size());
  for (std::size_t i = 0; i < a.truth.size(); ++i) {
    const auto& p = a.truth[i];
    const auto& q = b.truth[i];
    CHECK(p.id == q.id);
    CHECK(p.box.x == q.box.x);
    CHECK(p.box.y == q.box.y);
    CHECK(p.box.w == q.box.w);
    CHECK(p.box.h == q.box.h);
    REQUIRE(p.center.has_value() == q.center.has_value());
    if (p.center) CHECK(*p.center == *q.center);
    REQUIRE(p.radius.has_value() == q.radius.has_value());
    if (p.radius) CHECK(*p.radius == *q.radius);
  }
}

}  // namespace

TEST_CASE("a sequence folder reads back exactly what was written", "[dataset]") {
  const ScratchDir scratch("agrimot_dataset");
  const std::string dir = (scratch / "plant_07").string();
  const SmallSequence source;
  write_sequence_folder(dir, source);

  for (const char* file :
       {"sequence.json", "clouds/000001.pcd", "clouds/000002.pcd", "clouds/000005.pcd",
        "detections/000005.json", "gt/000005.json", "gt/gt.txt"}) {
    CHECK(std::filesystem::is_regular_file(scratch / ("plant_07/" + std::string(file))));
  }

  const SequenceFolder folder(dir);
  CHECK(folder.labelled());
  check_same_sequence(folder.sequence(), source.sequence());
  for (std::size_t k = 0; k < source.sequence().frames.size(); ++k) {
    INFO("frame position " << k);
    check_same_frame(folder.frame(k), source.frame(k));
  }
  CHECK_THROWS_AS(folder.frame(3), agrimot::InvalidArgument);
}

TEST_CASE("masks read back box-cropped, around their box and every true pixel", "[dataset]") {
  const ScratchDir scratch("agrimot_dataset");
  const std::string dir = (scratch / "s").string();
  write_sequence_folder(dir, SmallSequence());
  const FrameRecord first = SequenceFolder(dir).frame(0);
  // Box (1.25, 0.5, 2.5000000000000004, 2) reaches into pixel columns 1..3 and rows 0..2; the
  // mask's pixels (columns 1..3, rows 1..2) lie inside it.
  const auto& a = first.detections[0].mask.region();
  CHECK(a.x == 1);
  CHECK(a.y == 0);
  CHECK(a.w == 3);
  CHECK(a.h == 3);
  // Box (3, 2, 2, 2) covers columns 3..4, rows 2..3; the pixel (0, 0) widens it to the whole frame.
  const auto& b = first.detections[1].mask.region();
  CHECK(b.x == 0);
  CHECK(b.y == 0);
  CHECK(b.w == 5);
  CHECK(b.h == 4);
}

TEST_CASE("gt.txt holds the JSON ground truth as MOTChallenge lines", "[dataset]") {
  const ScratchDir scratch("agrimot_dataset");
  const std::string dir = (scratch / "s").string();
  write_sequence_folder(dir, SmallSequence());
  const SequenceFolder folder(dir);
  const auto records = agrimot::io::read_mot_txt((scratch / "s/gt/gt.txt").string());

  std::size_t at = 0;
  for (std::size_t k = 0; k < folder.sequence().frames.size(); ++k) {
    for (const auto& o : folder.frame(k).truth) {
      REQUIRE(at < records.size());
      const auto& r = records[at++];
      CHECK(r.frame == static_cast<std::size_t>(folder.sequence().frames[k].index));
      CHECK(r.id == o.id);
      CHECK(r.box.x == o.box.x);
      CHECK(r.box.y == o.box.y);
      CHECK(r.box.w == o.box.w);
      CHECK(r.box.h == o.box.h);
      CHECK(r.conf == 1);  // considered
      CHECK(r.x == 1);     // MOTChallenge class 1
      CHECK(r.y == 1);     // visibility 1
    }
  }
  CHECK(at == records.size());
  CHECK(records.size() == 3);
}

TEST_CASE("an unlabelled sequence has no gt folder and frames without truth", "[dataset]") {
  const ScratchDir scratch("agrimot_dataset");
  const std::string dir = (scratch / "s").string();
  write_sequence_folder(dir, SmallSequence(), GroundTruth::omit);
  CHECK_FALSE(std::filesystem::exists(scratch / "s/gt"));
  const SequenceFolder folder(dir);
  CHECK_FALSE(folder.labelled());
  CHECK(folder.frame(0).truth.empty());
  CHECK(folder.frame(0).detections.size() == 2);
}

TEST_CASE("sequence.json may name other files per frame", "[dataset]") {
  const ScratchDir scratch("agrimot_dataset");
  const std::string dir = (scratch / "s").string();
  write_sequence_folder(dir, SmallSequence());
  std::filesystem::rename(scratch / "s/clouds/000002.pcd", scratch / "s/second.pcd");
  const auto file = (scratch / "s/sequence.json").string();
  auto j = nlohmann::json::parse(agrimot::io::detail::read_text_file(file));
  j["frames"][1]["cloud"] = "second.pcd";
  agrimot::io::detail::write_text_file(file, j.dump());
  const SequenceFolder folder(dir);
  CHECK(folder.files(1).cloud == "second.pcd");
  CHECK(folder.files(1).detections == "detections/000002.json");
  check_same_frame(folder.frame(1), SmallSequence().frame(1));
}

TEST_CASE("list_sequence_folders finds the sequence folders of a root, sorted", "[dataset]") {
  const ScratchDir scratch("agrimot_dataset");
  write_sequence_folder((scratch / "plant_b").string(), SmallSequence());
  write_sequence_folder((scratch / "plant_a").string(), SmallSequence());
  std::filesystem::create_directories(scratch / "notes");  // no sequence.json: not a sequence

  const auto found = list_sequence_folders(scratch.path().string());
  REQUIRE(found.size() == 2);
  CHECK(std::filesystem::path(found[0]).filename() == "plant_a");
  CHECK(std::filesystem::path(found[1]).filename() == "plant_b");

  const std::string one = (scratch / "plant_b").string();
  CHECK(list_sequence_folders(one) == std::vector<std::string>{one});
  CHECK_THROWS_WITH(list_sequence_folders((scratch / "notes").string()),
                    Catch::Contains("no sequence folder"));
  CHECK_THROWS_WITH(list_sequence_folders((scratch / "absent").string()),
                    Catch::Contains("not a folder"));
}
