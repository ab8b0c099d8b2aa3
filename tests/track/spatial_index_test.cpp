// The spatial index, deferred prediction and the lifecycle without passes over all tracks do not
// change the world model: on random row scenes (misses, false positives, duplicates, two labels,
// detections with wide covariances, a camera that comes back) Tracker with and without the index
// gives, frame by frame, what the paper's algorithm written plainly (reference_tracker.hpp) gives.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <agrimot/track/tracker.hpp>

#include "reference_tracker.hpp"

namespace {

using agrimot::Detection3d;
using agrimot::TrackerConfig;

struct SceneOptions {
  int fruit = 170;
  double row_length = 2.0;  ///< m along x
  double view = 0.4;        ///< width of the camera's view along the row (m)
  double step = 0.02;       ///< camera motion per frame (m)
  int frames = 100;
  double wide_detections = 0.05;  ///< share of detections with a centroid-like 3 cm sigma
};

/// A symmetric positive definite covariance with axis sigmas around `sigma` in a random frame.
Eigen::Matrix3d random_covariance(std::mt19937_64& rng, double sigma) {
  std::uniform_real_distribution<double> scale(0.5, 1.5);
  const Eigen::Quaterniond q = Eigen::Quaterniond::UnitRandom();
  const Eigen::Matrix3d R = q.toRotationMatrix();
  const Eigen::Vector3d s(sigma * scale(rng), sigma * scale(rng), sigma * scale(rng));
  const Eigen::Matrix3d c = R * s.cwiseAbs2().asDiagonal() * R.transpose();
  return 0.5 * (c + c.transpose());
}

struct Scene {
  std::vector<std::vector<Detection3d>> frames;
  std::vector<double> stamps;
};

/// Fruit in a 0.4 m deep, 0.8 m high row. The first frame sees the whole row from afar (so the
/// world model is large enough for the index's grid from the start); then the camera drives along
/// it for 70 % of the frames and back, so that tracks missed for many frames are seen again.
Scene make_scene(const SceneOptions& o, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::vector<Eigen::Vector3d> fruit;
  std::vector<int> label;
  for (int i = 0; i < o.fruit; ++i) {
    fruit.emplace_back(o.row_length * unit(rng), 0.4 * unit(rng), 0.8 * unit(rng));
    label.push_back(unit(rng) < 0.1 ? 1 : 0);
  }
  Scene scene;
  double stamp = 0;
  for (int f = 0; f < o.frames; ++f) {
    const int turn = o.frames * 7 / 10;
    const double x = f < turn ? f * o.step : (2 * turn - f) * o.step;
    const double view = f == 0 ? 2 * o.row_length : o.view;
    std::vector<Detection3d> detections;
    const auto detect = [&](const Eigen::Vector3d& p, int lab) {
      const double sigma = unit(rng) < o.wide_detections ? 0.03 : 0.002 + 0.006 * unit(rng);
      Detection3d d;
      d.position.cov = random_covariance(rng, sigma);
      const Eigen::LLT<Eigen::Matrix3d> llt(d.position.cov);
      d.position.mean = p + llt.matrixL() * Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng));
      d.label = lab;
      d.box = {100 * unit(rng), 100 * unit(rng), 20, 20};
      d.score = unit(rng);
      detections.push_back(d);
    };
    for (int i = 0; i < o.fruit; ++i) {
      if (std::abs(fruit[i].x() - x) > view / 2 || unit(rng) < 0.15) continue;
      detect(fruit[i], label[i]);
      if (unit(rng) < 0.03) detect(fruit[i], label[i]);  // a duplicate detection
    }
    const int false_positives = static_cast<int>(0.05 * static_cast<double>(detections.size()));
    for (int k = 0; k < false_positives; ++k) {
      detect({x + o.view * (unit(rng) - 0.5), 0.4 * unit(rng), 0.8 * unit(rng)}, 0);
    }
    std::shuffle(detections.begin(), detections.end(), rng);
    scene.frames.push_back(detections);
    scene.stamps.push_back(stamp);
    if (unit(rng) < 0.9) stamp += 0.1;  // now and then two frames with one stamp
  }
  return scene;
}

template <class Tracker, class Reference>
void check_same_world(const Tracker& tracker, const Reference& reference) {
  const auto& ours = tracker.tracks();
  const auto& theirs = reference.tracks();
  REQUIRE(ours.size() == theirs.size());
  std::size_t confirmed = 0;
  for (std::size_t i = 0; i < ours.size(); ++i) {
    const auto& a = ours[i];
    const auto& b = theirs[i];
    CAPTURE(i, b.id);
    REQUIRE(a.id() == b.id);
    REQUIRE(a.status() == b.status);
    REQUIRE(a.hits() == b.hits);
    REQUIRE(a.consecutive_hits() == b.consecutive_hits);
    REQUIRE(a.misses() == b.misses);
    REQUIRE(a.age() == b.age);
    REQUIRE(a.last_frame() == b.last_frame);
    REQUIRE(a.label() == b.label);
    REQUIRE(a.score() == b.score);
    REQUIRE(a.box().x == b.box.x);
    REQUIRE((a.state().mean - b.x.mean).cwiseAbs().maxCoeff() <= 1e-12);
    REQUIRE((a.state().cov - b.x.cov).cwiseAbs().maxCoeff() <=
            1e-12 * b.x.cov.cwiseAbs().maxCoeff());
    confirmed += b.status == agrimot::TrackStatus::confirmed ? 1 : 0;
  }
  CHECK(tracker.confirmed_count() == confirmed);
}

/// Runs one scene through Tracker with the index, Tracker without it (unless `index_only`) and the
/// reference, checking every frame's result and, every 10 frames and at the end, the whole world
/// model.
template <class Model>
void compare_on_scene(TrackerConfig config, const Scene& scene, const Model& model,
                      bool index_only = false) {
  config.spatial_index = true;
  agrimot::Tracker<Model> indexed(config, model);
  config.spatial_index = false;
  agrimot::Tracker<Model> costed_all(config, model);
  agrimot::test::ReferenceTracker<Model> reference(config, model);
  agrimot::FrameResult result;
  for (std::size_t f = 0; f < scene.frames.size(); ++f) {
    CAPTURE(f);
    const auto expected = reference.step(scene.frames[f], scene.stamps[f]);
    indexed.step(scene.frames[f], scene.stamps[f], result);
    REQUIRE(result.detection_track == expected.detection_track);
    REQUIRE(result.births == expected.births);
    REQUIRE(result.removals == expected.removals);
    if (!index_only) {
      const auto plain = costed_all.step(scene.frames[f], scene.stamps[f]);
      REQUIRE(plain.detection_track == expected.detection_track);
      REQUIRE(plain.removals == expected.removals);
    }
    if (f % 10 == 0) check_same_world(indexed, reference);
  }
  check_same_world(indexed, reference);
  if (!index_only) check_same_world(costed_all, reference);
}

void compare_static(const TrackerConfig& config, const SceneOptions& options, std::uint64_t seed,
                    bool index_only = false) {
  agrimot::ConstantPosition3d model;
  model.q = config.process_noise;
  compare_on_scene(config, make_scene(options, seed), model, index_only);
}

}  // namespace

TEST_CASE("the spatial index changes nothing under the paper preset, both gate policies") {
  for (auto policy : {agrimot::GatePolicy::forbid, agrimot::GatePolicy::unassigned_cost}) {
    CAPTURE(static_cast<int>(policy));
    auto config = TrackerConfig::paper();
    config.gate_policy = policy;
    compare_static(config, {}, 11);
  }
}

TEST_CASE("the spatial index changes nothing under the recommended preset, both gate policies") {
  for (auto policy : {agrimot::GatePolicy::forbid, agrimot::GatePolicy::unassigned_cost}) {
    CAPTURE(static_cast<int>(policy));
    auto config = TrackerConfig::recommended();
    config.gate_policy = policy;
    compare_static(config, {}, 12);
  }
}

TEST_CASE("frames with more than 64 candidate tracks give the reference's world model too") {
  // The assignment finds the components of a frame from bit masks of its candidate tracks when
  // there are at most 64 of them, by union-find otherwise. Here the camera sees the whole row on
  // every frame: about 150 detections, each with a candidate track.
  SceneOptions options;
  options.view = 2 * options.row_length;
  options.frames = 15;
  for (auto config : {TrackerConfig::paper(), TrackerConfig::recommended()}) {
    compare_static(config, options, 19);
  }
}

TEST_CASE("the spatial index changes nothing with births confirmed at once or late, and expiry") {
  auto config = TrackerConfig::paper();
  config.cost = agrimot::CostModel::innovation;
  config.n_init = 0;
  config.max_misses = 8;
  compare_static(config, {}, 13);
  config = TrackerConfig::recommended();
  config.n_init = 3;
  config.max_misses = 2;
  compare_static(config, {}, 14);
}

TEST_CASE("the spatial index changes nothing with cells far smaller or larger than the gates") {
  // Fine cells: a wide detection's reach spans more cells than are listed, and each listed cell
  // is looked at instead. Coarse cells: everything shares a few cells.
  for (double cell : {0.002, 1.0}) {
    CAPTURE(cell);
    auto config = TrackerConfig::recommended();
    config.index_cell = cell;
    SceneOptions options;
    options.wide_detections = 0.2;
    compare_static(config, options, 15, true);
  }
}

TEST_CASE("tracks whose reach outgrows the coarsest grid are still paired (paper, large q)") {
  // With 1 µm cells the coarsest level holds reaches up to 0.52 m (and points beyond 1 m from the
  // origin share the edge cells); at q = 0.01 m² per frame a missed track under the paper cost
  // (reach sqrt(7.81 k q)) passes that after 4 frames and is then checked against every
  // detection. Without noise no track ever changes level.
  auto config = TrackerConfig::paper();
  config.index_cell = 1e-6;
  config.process_noise = 0.01;
  SceneOptions options;
  options.frames = 80;
  compare_static(config, options, 16, true);
  config = TrackerConfig::paper();
  config.process_noise = 0;
  compare_static(config, options, 17);
}

TEST_CASE("a model predicted on every frame gives the reference's world model too") {
  auto config = TrackerConfig::recommended();
  agrimot::ConstantVelocity<double, 3> model;
  model.acceleration_psd = 1e-4;
  SceneOptions options;
  options.fruit = 150;
  options.frames = 50;
  compare_on_scene(config, make_scene(options, 18), model);
}
