// The single-precision tracker end to end: Tracker3f on the five-fruit scene of
// five_fruits_test.cpp, checked against the fruit it was generated from and against Tracker3d
// on the same detections.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <utility>
#include <vector>

#include <agrimot/track/tracker.hpp>

namespace {

struct Frame {
  std::vector<agrimot::Detection3d> in_double;
  std::vector<agrimot::Detection3f> in_float;
  std::vector<int> fruit;  ///< per detection: which fruit it is of
};

/// Five fruits 4 cm apart along x at (0.04 k, 0.6, 1.0) m, seen with 5 mm noise and 20 % misses;
/// the float detections are the double ones rounded to float.
std::vector<Frame> five_fruit_frames(unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 0.005);
  std::bernoulli_distribution missed(0.2);
  std::vector<Frame> frames(100);
  for (auto& frame : frames) {
    for (int fruit = 0; fruit < 5; ++fruit) {
      if (missed(rng)) continue;
      agrimot::Detection3d d;
      d.position.mean =
          Eigen::Vector3d(0.04 * fruit + noise(rng), 0.6 + noise(rng), 1.0 + noise(rng));
      d.position.cov = 0.005 * 0.005 * Eigen::Matrix3d::Identity();
      d.box = {10, 20, 30, 40};
      d.score = 0.9;
      agrimot::Detection3f f;
      f.position.mean = d.position.mean.cast<float>();
      f.position.cov = d.position.cov.cast<float>();
      f.box = {10.f, 20.f, 30.f, 40.f};
      f.score = 0.9f;
      frame.in_double.push_back(d);
      frame.in_float.push_back(f);
      frame.fruit.push_back(fruit);
    }
  }
  return frames;
}

}  // namespace

TEST_CASE("a float tracker finds the five fruits, where they are, as the double tracker does") {
  static_assert(std::is_same_v<agrimot::Tracker3f::Scalar, float>);
  static_assert(std::is_same_v<agrimot::Tracker3f::DetectionType, agrimot::Detection3f>);
  // How far a confirmed track may be from its fruit: five standard deviations of the filter's
  // steady-state estimate, an exponential average with gain K of detections with sigma 5 mm,
  // whose sigma is 5 mm · sqrt(K / (2 − K)). Under paper, q = 1e-3 m² per step dwarfs R = 2.5e-5
  // m², K ≈ 0.98 and the sigma is ≈ 5 mm; under recommended the (1 mm)² floor holds P at 1e-6 m²,
  // so K ≈ 1e-6 / (1e-6 + 2.5e-5) ≈ 0.038 and the sigma is ≈ 0.7 mm.
  const std::pair<agrimot::TrackerConfig, double> presets[] = {
      {agrimot::TrackerConfig::paper(), 5 * 0.005},
      {agrimot::TrackerConfig::recommended(), 5 * 0.0007}};
  for (const auto& [config, bound] : presets) {
    for (unsigned seed = 1; seed <= 5; ++seed) {
      CAPTURE(seed);
      const auto frames = five_fruit_frames(seed);
      agrimot::Tracker3f single(config);
      agrimot::Tracker3d twice(config);
      for (std::size_t f = 0; f < frames.size(); ++f) {
        const float stamp = 0.1f * static_cast<float>(f);
        const auto a = single.step(frames[f].in_float, stamp);
        const auto b = twice.step(frames[f].in_double, static_cast<double>(stamp));
        // Fruit 4 cm apart with 5 mm noise leave no pair near the gate's edge, so rounding to
        // float changes no association.
        REQUIRE(a.detection_track == b.detection_track);
        REQUIRE(a.births == b.births);
        REQUIRE(a.removals == b.removals);
      }
      REQUIRE(single.confirmed_count() == 5);
      REQUIRE(single.tracks().size() == twice.tracks().size());
      for (std::size_t i = 0; i < single.tracks().size(); ++i) {
        const auto& t = single.tracks()[i];
        const auto& u = twice.tracks()[i];
        REQUIRE(t.id() == u.id());
        REQUIRE(t.hits() == u.hits());
        REQUIRE(t.confirmed() == u.confirmed());
        if (t.confirmed()) {
          const Eigen::Vector3f p = t.position().mean;
          const double k = std::round(static_cast<double>(p.x()) / 0.04);
          CHECK(std::abs(static_cast<double>(p.x()) - 0.04 * k) < bound);
          CHECK(std::abs(static_cast<double>(p.y()) - 0.6) < bound);
          CHECK(std::abs(static_cast<double>(p.z()) - 1.0) < bound);
        }
        // The float state follows the double one to float rounding (relative precision 6e-8 per
        // operation, a few hundred operations): 10 µm on the mean, 1e-4 relative on the
        // covariance leave two orders of magnitude of margin.
        CHECK((t.position().mean.cast<double>() - u.position().mean).norm() < 1e-5);
        CHECK((t.position().cov.cast<double>() - u.position().cov).norm() <
              1e-4 * u.position().cov.norm());
      }
    }
  }
}
