// Tracker::step is all or nothing: a frame on which it throws leaves the tracker as it was, to
// the last bit, and every later frame gives what a tracker that never saw the bad frame gives.
// The bad frame is a real one: a track and a detection whose covariances are finite and valid
// but so large that their sum, the innovation covariance S = P + R, overflows, so that the Kalman
// update throws NumericalError after other detections of the frame have been matched.
#include <catch2/catch.hpp>
#include <cstring>
#include <limits>
#include <type_traits>
#include <vector>

#include "../same_world.hpp"
#include "agrimot/track/tracker.hpp"

namespace all_or_nothing {

using agrimot::FrameResult;
using agrimot::TrackStatus;

using agrimot::test::require_same_result;
using agrimot::test::require_same_world;

template <class Scalar>
agrimot::Detection<Scalar> detection(Scalar x, Scalar y, Scalar z, Scalar var, int label) {
  agrimot::Detection<Scalar> d;
  d.position.mean << x, y, z;
  d.position.cov = var * Eigen::Matrix<Scalar, 3, 3>::Identity();
  d.label = label;
  d.box = {x, y, 10, 10};
  d.score = Scalar(0.75);
  return d;
}

/// A grid of `n` fruit of label 0, 8 cm apart, each seen on the frames where (index + frame) % 3
/// is not 0, so that on each frame some tracks missed one or two frames (deferred predictions to
/// catch up) and the rest are updated; a small offset per frame keeps the updates non-trivial.
template <class Scalar>
std::vector<agrimot::Detection<Scalar>> fruit_frame(int n, int frame) {
  std::vector<agrimot::Detection<Scalar>> out;
  for (int i = 0; i < n; ++i) {
    if ((i + frame) % 3 == 0) continue;
    const Scalar wobble = Scalar(0.001) * static_cast<Scalar>((frame * 7 + i) % 5 - 2);
    out.push_back(detection<Scalar>(Scalar(0.08) * static_cast<Scalar>(i % 20) + wobble,
                                    Scalar(0.08) * static_cast<Scalar>(i / 20), Scalar(1) - wobble,
                                    Scalar(1e-4), 0));
  }
  return out;
}

/// The scenario for one tracker type: frames 1 to 3 build a world model of `n` fruit, and frame 3
/// starts a "huge" track of label 1 (variance 0.6 × the largest number); frame 4 sees the fruit,
/// a new one, and, last, a huge detection of label 1, whose update overflows S; frames 4 to 9
/// follow without it.
template <class TrackerType>
void check_failed_frame_changes_nothing(const agrimot::TrackerConfig& config, int n) {
  using Scalar = typename TrackerType::Scalar;
  const Scalar huge = Scalar(0.6) * std::numeric_limits<Scalar>::max();
  const Scalar dt = Scalar(0.1);
  TrackerType tracker(config);
  for (int f = 1; f <= 3; ++f) {
    auto frame = fruit_frame<Scalar>(n, f);
    if (f == 3) frame.push_back(detection<Scalar>(5, 0, 0, huge, 1));
    tracker.step(frame, dt * static_cast<Scalar>(f));
  }
  const auto& huge_track = tracker.tracks().back();
  REQUIRE(huge_track.label() == 1);
  REQUIRE(huge_track.state().cov(0, 0) >= huge);

  const TrackerType before = tracker;  // never sees the bad frame
  auto bad = fruit_frame<Scalar>(n, 4);
  bad.push_back(detection<Scalar>(Scalar(-1), Scalar(-1), Scalar(-1), Scalar(1e-4), 0));  // a birth
  bad.push_back(detection<Scalar>(5, 0, 0, huge, 1));
  FrameResult result;
  REQUIRE_THROWS_AS(tracker.step(bad, dt * 4, result), agrimot::NumericalError);
  require_same_world(tracker, before);

  // A second try fails the same way and changes nothing either.
  REQUIRE_THROWS_AS(tracker.step(bad, dt * 4), agrimot::NumericalError);
  require_same_world(tracker, before);

  TrackerType never_failed = before;
  for (int f = 4; f <= 9; ++f) {
    INFO("frame " << f);
    auto frame = fruit_frame<Scalar>(n, f);
    frame.push_back(detection<Scalar>(Scalar(-1), Scalar(-1), Scalar(-0.1) * static_cast<Scalar>(f),
                                      Scalar(1e-4), 0));
    const FrameResult a = tracker.step(frame, dt * static_cast<Scalar>(f));
    const FrameResult b = never_failed.step(frame, dt * static_cast<Scalar>(f));
    require_same_result(a, b);
    require_same_world(tracker, never_failed);
  }
}

agrimot::TrackerConfig keeping_config() {
  agrimot::TrackerConfig config = agrimot::TrackerConfig::paper();
  config.max_misses = 4;  // a confirmed track survives the frames it misses here, and expiry runs
  return config;
}

TEST_CASE("step half-applied a frame on a NumericalError: Tracker3d", "[tracker][exceptions]") {
  // Few tracks (no grid) and many (the spatial index's grid, built from 128 tracks on).
  check_failed_frame_changes_nothing<agrimot::Tracker3d>(keeping_config(), 12);
  check_failed_frame_changes_nothing<agrimot::Tracker3d>(keeping_config(), 160);
  agrimot::TrackerConfig all_pairs = keeping_config();
  all_pairs.spatial_index = false;
  check_failed_frame_changes_nothing<agrimot::Tracker3d>(all_pairs, 12);
}

TEST_CASE("step half-applied a frame on a NumericalError: TrackerCv3d", "[tracker][exceptions]") {
  check_failed_frame_changes_nothing<agrimot::TrackerCv3d>(keeping_config(), 12);
}

TEST_CASE("step half-applied a frame on a NumericalError: Tracker3f", "[tracker][exceptions]") {
  check_failed_frame_changes_nothing<agrimot::Tracker3f>(keeping_config(), 12);
}

}  // namespace all_or_nothing
