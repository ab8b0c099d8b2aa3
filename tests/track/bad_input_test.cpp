// Bad input reaches the caller as agrimot::InvalidArgument and leaves the world model untouched.
#include <catch2/catch.hpp>

#include <limits>

#include <agrimot/track/tracker.hpp>

#include "test_detections.hpp"

using agrimot::test::detection_at;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

/// A tracker holding one confirmed track at the origin, seen at stamp 1.
agrimot::Tracker3d tracker_with_one_track() {
  auto config = agrimot::TrackerConfig::paper();
  config.n_init = 0;
  agrimot::Tracker3d tracker(config);
  tracker.step({detection_at(0, 0, 1, 1e-4)}, 1.0);
  return tracker;
}

void check_rejected_and_unchanged(agrimot::Detection3d bad) {
  auto tracker = tracker_with_one_track();
  const auto before = tracker.tracks().at(0).position();
  CHECK_THROWS_AS(tracker.step({detection_at(0, 0, 1, 1e-4), bad}, 2.0), agrimot::InvalidArgument);
  REQUIRE(tracker.tracks().size() == 1);
  CHECK(tracker.frame() == 1);
  CHECK(tracker.tracks()[0].position().mean == before.mean);
  CHECK(tracker.tracks()[0].position().cov == before.cov);
  CHECK(tracker.tracks()[0].hits() == 1);
}

}  // namespace

TEST_CASE("NaN or kInf in a detection mean is rejected") {
  for (double bad : {kNaN, kInf, -kInf}) {
    auto d = detection_at(0, 0, 1, 1e-4);
    d.position.mean.y() = bad;
    check_rejected_and_unchanged(d);
  }
}

TEST_CASE("NaN or kInf in a detection covariance is rejected") {
  for (double bad : {kNaN, kInf}) {
    auto d = detection_at(0, 0, 1, 1e-4);
    d.position.cov(1, 1) = bad;
    check_rejected_and_unchanged(d);
  }
}

TEST_CASE("a non-symmetric covariance is rejected") {
  auto d = detection_at(0, 0, 1, 1e-4);
  d.position.cov(0, 2) = 5e-5;
  check_rejected_and_unchanged(d);
}

TEST_CASE("a covariance that is not positive definite is rejected") {
  auto singular = detection_at(0, 0, 1, 1e-4);
  singular.position.cov(2, 2) = 0;
  check_rejected_and_unchanged(singular);
  auto indefinite = detection_at(0, 0, 1, 1e-4);
  indefinite.position.cov(0, 1) = indefinite.position.cov(1, 0) = 2e-4;  // |ρ| > 1
  check_rejected_and_unchanged(indefinite);
  check_rejected_and_unchanged(detection_at(0, 0, 1, -1e-4));
}

TEST_CASE("a non-finite score or box is rejected") {
  auto d = detection_at(0, 0, 1, 1e-4);
  d.score = kNaN;
  check_rejected_and_unchanged(d);
  d = detection_at(0, 0, 1, 1e-4);
  d.box.w = kInf;
  check_rejected_and_unchanged(d);
}

TEST_CASE("a stamp that is not finite or goes back in time is rejected") {
  auto tracker = tracker_with_one_track();
  CHECK_THROWS_AS(tracker.step({}, kNaN), agrimot::InvalidArgument);
  CHECK_THROWS_AS(tracker.step({}, 0.5), agrimot::InvalidArgument);
  CHECK(tracker.frame() == 1);
  CHECK(tracker.tracks().size() == 1);
  CHECK_NOTHROW(tracker.step({}, 1.0));  // the same stamp again is allowed (dt = 0)
}

TEST_CASE("an empty frame before any track and an empty frame after are ordinary frames") {
  agrimot::Tracker3d tracker;
  const auto first = tracker.step({}, 0.0);
  CHECK(first.frame == 1);
  CHECK(first.births.empty());
  CHECK(tracker.tracks().empty());
  auto with_track = tracker_with_one_track();
  const auto result = with_track.step({}, 2.0);
  CHECK(result.detection_track.empty());
  CHECK(with_track.tracks().at(0).misses() == 1);
}

TEST_CASE("an invalid configuration is rejected at construction") {
  auto config = agrimot::TrackerConfig::paper();
  config.n_init = -1;
  CHECK_THROWS_AS(agrimot::Tracker3d(config), agrimot::InvalidArgument);
  config = agrimot::TrackerConfig::paper();
  config.gate = kNaN;
  CHECK_THROWS_AS(agrimot::Tracker3d(config), agrimot::InvalidArgument);
  config = agrimot::TrackerConfig::paper();
  config.recovery_gate = 1.0;  // below the gate
  CHECK_THROWS_AS(agrimot::Tracker3d(config), agrimot::InvalidArgument);
  config = agrimot::TrackerConfig::paper();
  config.max_misses = -3;
  CHECK_THROWS_AS(agrimot::Tracker3d(config), agrimot::InvalidArgument);
}
