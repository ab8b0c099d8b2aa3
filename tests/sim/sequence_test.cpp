#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <thread>

#include "agrimot/core/error.hpp"
#include "agrimot/perception/roi.hpp"
#include "agrimot/sim/simulated_sequence.hpp"

using namespace agrimot;
using namespace agrimot::sim;

namespace {

SimulationConfig oracle_config(int heights = 10) {
  SimulationConfig c;
  c.detector = DetectorMode::oracle;
  c.heights = heights;
  return c;
}

bool same_cloud(const PointCloud<float>& a, const PointCloud<float>& b) {
  return a.width() == b.width() && a.height() == b.height() &&
         std::memcmp(a.data(), b.data(), 3 * a.size() * sizeof(float)) == 0;
}

void check_same(const FrameRecord& a, const FrameRecord& b) {
  CHECK(same_cloud(a.cloud, b.cloud));
  REQUIRE(a.detections.size() == b.detections.size());
  for (std::size_t i = 0; i < a.detections.size(); ++i) {
    CHECK(a.detections[i].score == b.detections[i].score);
    CHECK(a.detections[i].box.x == b.detections[i].box.x);
    CHECK(a.detections[i].box.w == b.detections[i].box.w);
    CHECK(a.detections[i].mask == b.detections[i].mask);
  }
  REQUIRE(a.truth.size() == b.truth.size());
  for (std::size_t i = 0; i < a.truth.size(); ++i) {
    CHECK(a.truth[i].id == b.truth[i].id);
    CHECK(a.truth[i].box.y == b.truth[i].box.y);
  }
}

}  // namespace

TEST_CASE("the sequence describes the paper's recording of one plant") {
  const SimulatedSequence seq(oracle_config());
  const Sequence& s = seq.sequence();
  CHECK(s.name == "plant_01");
  CHECK(s.camera.width == 960);
  CHECK(s.camera.height == 540);
  REQUIRE(s.frames.size() == 100);
  CHECK(s.frames[0].index == 1);
  CHECK(s.frames[99].height_step == 10);
  CHECK(s.frames[99].stamp == 99.0);
  SimulationConfig c = oracle_config(3);
  c.viewpoints = 5;
  c.plant = 4;
  const SimulatedSequence short_seq(c);
  CHECK(short_seq.sequence().name == "plant_05");
  CHECK(short_seq.sequence().frames.size() == 15);
}

TEST_CASE("every tomato of the plant of interest lies inside the ROI, 30 to 45 of them") {
  for (int plant = 0; plant < 7; ++plant) {
    SimulationConfig c = oracle_config(1);
    c.plant = plant;
    const SimulatedSequence seq(c);
    const std::vector<Fruit>& fruits = seq.fruits();
    CHECK(fruits.size() >= 30);
    CHECK(fruits.size() <= 45);
    for (std::size_t i = 0; i < fruits.size(); ++i) {
      const Fruit& f = fruits[i];
      CHECK(f.id == static_cast<int>(i) + 1);
      CHECK(f.plant == plant);
      CHECK(std::abs(f.center.x()) <= 0.18);
      CHECK(f.center.y() >= -0.78);
      CHECK(f.center.z() >= 0.42);
      CHECK(f.center.z() <= 1.5);
      CHECK(f.radius >= 0.015);
      CHECK(f.radius <= 0.035);
    }
  }
}

TEST_CASE("a frame depends on the config and its index only, not on the call order") {
  SimulationConfig c;
  c.heights = 2;
  const SimulatedSequence seq(c);
  const FrameRecord first = seq.frame(3);
  const FrameRecord other = seq.frame(17);
  const FrameRecord again = seq.frame(3);
  check_same(first, again);
  const SimulatedSequence copy(c);
  check_same(first, copy.frame(3));
  CHECK_FALSE(same_cloud(first.cloud, other.cloud));
  // Concurrent calls give the same frames.
  FrameRecord concurrent[2];
  std::thread a([&] { concurrent[0] = seq.frame(3); });
  std::thread b([&] { concurrent[1] = seq.frame(17); });
  a.join();
  b.join();
  check_same(concurrent[0], first);
  check_same(concurrent[1], other);
  c.seed = 2;
  const SimulatedSequence reseeded(c);
  CHECK(reseeded.fruits()[0].center != seq.fruits()[0].center);
}

TEST_CASE("the oracle sees exactly the visible tomatoes of the plant, without sensor noise") {
  const SimulatedSequence seq(oracle_config());
  const std::vector<Fruit>& fruits = seq.fruits();
  std::size_t frames_with_truth = 0;
  for (std::size_t k = 0; k < seq.sequence().frames.size(); k += 9) {
    const FrameRecord r = seq.frame(k);
    frames_with_truth += r.truth.empty() ? 0 : 1;
    REQUIRE(r.detections.size() == r.truth.size());
    const Eigen::Isometry3d to_camera = seq.sequence().frames[k].T_rob_cam.inverse();
    for (std::size_t i = 0; i < r.truth.size(); ++i) {
      const TruthObject& t = r.truth[i];
      const Detection2d& d = r.detections[i];
      REQUIRE(t.id >= 1);
      const Fruit& f = fruits[static_cast<std::size_t>(t.id - 1)];
      CHECK(*t.center == f.center);
      CHECK(*t.radius == f.radius);
      CHECK(d.score == 1.0);
      CHECK(d.box.x == t.box.x);
      CHECK(d.box.y == t.box.y);
      CHECK(d.box.w == t.box.w);
      CHECK(d.box.h == t.box.h);
      CHECK(d.mask.count() >= 30);
      // Every mask pixel sees the surface of this tomato, exactly (float precision).
      const Eigen::Vector3d c = to_camera * f.center;
      const Box<int>& region = d.mask.region();
      int off_surface = 0;
      for (int row = region.y; row < region.y + region.h; ++row) {
        for (int col = region.x; col < region.x + region.w; ++col) {
          if (!d.mask(row, col)) continue;
          const Eigen::Vector3d p = r.cloud.point(row, col).cast<double>();
          const bool on = r.cloud.valid(row, col) && std::abs((p - c).norm() - f.radius) < 2e-6;
          off_surface += on ? 0 : 1;
        }
      }
      CHECK(off_surface == 0);
    }
  }
  CHECK(frames_with_truth > 5);
}

TEST_CASE("a bad config or frame index is rejected") {
  SimulationConfig c;
  c.plant = 7;
  CHECK_THROWS_AS(SimulatedSequence(c), InvalidArgument);
  c = SimulationConfig{};
  c.heights = 11;
  CHECK_THROWS_AS(SimulatedSequence(c), InvalidArgument);
  c = SimulationConfig{};
  c.camera.fx = 0;
  CHECK_THROWS_AS(SimulatedSequence(c), InvalidArgument);
  c = SimulationConfig{};
  c.heights = 1;
  c.viewpoints = 2;
  const SimulatedSequence seq(c);
  CHECK_THROWS_AS(seq.frame(2), InvalidArgument);
}
