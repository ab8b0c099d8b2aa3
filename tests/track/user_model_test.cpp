// A motion model written by a user, outside the library: the tracker takes its scalar from it,
// gives it TrackerConfig::process_noise through its set_process_noise, predicts it on every frame
// (it has no deferred prediction) and runs its general Kalman update (H is not declared the
// identity). Checked frame by frame against reference_tracker.hpp, the paper's algorithm
// written plainly.
#include <catch2/catch.hpp>

#include <random>
#include <vector>

#include <agrimot/core/validation.hpp>
#include <agrimot/track/tracker.hpp>

#include "reference_tracker.hpp"

namespace {

/// A fruit on a plant that the arm may brush: it stays where it is, but its uncertainty grows
/// with time rather than per frame (Q = q dt I, a random walk of diffusion q m²/s).
struct RandomWalk3 {
  using ScalarType = double;
  static constexpr int state_dim = 3;
  static constexpr int measurement_dim = 3;
  using StateMatrix = Eigen::Matrix3d;
  using MeasurementMatrix = Eigen::Matrix3d;

  double diffusion = 1e-4;  ///< m²/s

  void set_process_noise(double q) { diffusion = q; }
  StateMatrix F(double dt) const {
    agrimot::require_non_negative(dt, "RandomWalk3: dt");
    return StateMatrix::Identity();
  }
  StateMatrix Q(double dt) const {
    agrimot::require_non_negative(dt, "RandomWalk3: dt");
    return diffusion * dt * StateMatrix::Identity();
  }
  MeasurementMatrix H() const { return MeasurementMatrix::Identity(); }
  agrimot::Gaussian3d initial_state(const agrimot::Gaussian3d& z) const { return z; }
};

static_assert(agrimot::is_tracker_model_v<RandomWalk3>);
static_assert(agrimot::has_set_process_noise_v<RandomWalk3>);

}  // namespace

TEST_CASE("a user's own motion model tracks as the paper's algorithm written plainly does") {
  auto config = agrimot::TrackerConfig::recommended();
  config.process_noise = 2e-5;  // m²/s, through RandomWalk3::set_process_noise
  agrimot::Tracker<RandomWalk3> tracker(config);
  CHECK(tracker.model().diffusion == 2e-5);
  RandomWalk3 model;
  model.diffusion = 2e-5;
  agrimot::test::ReferenceTracker<RandomWalk3> reference(config, model);

  // Twelve fruits along a row seen by a camera that moves along it, 3 mm noise, 20 % misses,
  // irregular frame times (so that Q = q dt matters).
  std::mt19937_64 rng(11);
  std::normal_distribution<double> noise(0.0, 0.003);
  std::bernoulli_distribution missed(0.2);
  std::uniform_real_distribution<double> gap(0.05, 0.5);
  double stamp = 0;
  for (int f = 0; f < 80; ++f) {
    CAPTURE(f);
    std::vector<agrimot::Detection3d> detections;
    const double camera = 0.01 * f;
    for (int fruit = 0; fruit < 12; ++fruit) {
      const double x = 0.05 * fruit;
      if (std::abs(x - camera) > 0.2 || missed(rng)) continue;
      agrimot::Detection3d d;
      d.position = {Eigen::Vector3d(x + noise(rng), 0.6 + noise(rng), 1.0 + noise(rng)),
                    0.003 * 0.003 * Eigen::Matrix3d::Identity()};
      detections.push_back(d);
    }
    stamp += gap(rng);
    const auto expected = reference.step(detections, stamp);
    const auto result = tracker.step(detections, stamp);
    REQUIRE(result.detection_track == expected.detection_track);
    REQUIRE(result.births == expected.births);
    REQUIRE(result.removals == expected.removals);
  }
  const auto& tracks = tracker.tracks();
  REQUIRE(tracks.size() == reference.tracks().size());
  for (std::size_t i = 0; i < tracks.size(); ++i) {
    const auto& a = tracks[i];
    const auto& b = reference.tracks()[i];
    REQUIRE(a.id() == b.id);
    CHECK(a.hits() == b.hits);
    CHECK((a.state().mean - b.x.mean).cwiseAbs().maxCoeff() <= 1e-12);
    CHECK((a.state().cov - b.x.cov).cwiseAbs().maxCoeff() <= 1e-12 * b.x.cov.norm());
  }
}
