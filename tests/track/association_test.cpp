// Association: gating before the solve, the two gate policies, the birth gate, labels, and the
// Kalman fusion of associated detections. Costs are worked out by hand in the comments.
#include <catch2/catch.hpp>

#include <cmath>

#include <agrimot/track/tracker.hpp>

#include "test_detections.hpp"

using agrimot::TrackId;
using agrimot::test::detection_at;

namespace {

// Tracks born with variance 0.01 m² and predicted once with q = 1e-3 m² have variance 0.011 m²,
// so a detection dx metres away along x costs dx² / 0.011 under the paper's cost.
constexpr double kBirthVar = 0.01;
constexpr double kPredictedVar = 0.011;

agrimot::Tracker3d two_tracks(const agrimot::TrackerConfig& config, double xa, double xb) {
  agrimot::Tracker3d tracker(config);
  tracker.step({detection_at(xa, 0, 1, kBirthVar), detection_at(xb, 0, 1, kBirthVar)}, 0.0);
  REQUIRE(tracker.tracks().size() == 2);
  return tracker;
}

agrimot::TrackerConfig paper_n0() {
  auto config = agrimot::TrackerConfig::paper();
  config.n_init = 0;
  return config;
}

}  // namespace

TEST_CASE("gating before the solve: a far false positive cannot displace a true association") {
  // Tracks A at x = 0 and B at x = 0.3; d1 at 0.05 is A's, d2 at -10 is a false positive.
  // Costs: A-d1 0.0025/0.011 = 0.23, B-d1 0.0625/0.011 = 5.7 (inside the 7.81 gate),
  // A-d2 100/0.011 = 9091, B-d2 106.09/0.011 = 9645. On raw costs the solve prefers
  // {A-d2, B-d1} (9096.7 < 9645.2); discarding A-d2 afterwards would leave d1 on B.
  // Gating first forbids d2 entirely, and d1 goes to A.
  CHECK(0.0025 / kPredictedVar + 106.09 / kPredictedVar >
        100 / kPredictedVar + 0.0625 / kPredictedVar);
  auto tracker = two_tracks(paper_n0(), 0.0, 0.3);
  const auto result =
      tracker.step({detection_at(0.05, 0, 1, kBirthVar), detection_at(-10, 0, 1, kBirthVar)}, 1.0);
  CHECK(result.detection_track[0] == 1);  // A
  CHECK(result.detection_track[1] == 3);  // a new track
  CHECK(result.births == std::vector<TrackId>{3});
}

TEST_CASE("forbid matches as many pairs as it can; unassigned_cost prefers one cheap pair") {
  // A at 0, B at 0.2875; d1 at 0.01, d2 at -0.2775 (sqrt(7 * 0.011) = 0.2775).
  // Costs: A-d1 = 0.0001/0.011 = 0.009, B-d1 = 0.2775²/0.011 = 7.0, A-d2 = 7.0,
  // B-d2 = 0.565²/0.011 = 29 (forbidden).
  // forbid: the only complete matching {A-d2, B-d1} (14.0) beats the single pair A-d1.
  // unassigned_cost: {A-d1} + B and d2 unmatched = 0.009 + 2 * 7.81/2 = 7.82 < 14.0.
  const double xb = 0.01 + std::sqrt(7 * kPredictedVar);
  const double xd2 = -std::sqrt(7 * kPredictedVar);
  const std::vector<agrimot::Detection3d> frame = {detection_at(0.01, 0, 1, kBirthVar),
                                                   detection_at(xd2, 0, 1, kBirthVar)};
  SECTION("forbid") {
    auto tracker = two_tracks(paper_n0(), 0.0, xb);
    const auto result = tracker.step(frame, 1.0);
    CHECK(result.detection_track == std::vector<TrackId>{2, 1});
    CHECK(result.births.empty());
  }
  SECTION("unassigned_cost") {
    auto config = paper_n0();
    config.gate_policy = agrimot::GatePolicy::unassigned_cost;
    auto tracker = two_tracks(config, 0.0, xb);
    const auto result = tracker.step(frame, 1.0);
    CHECK(result.detection_track == std::vector<TrackId>{1, 3});
    CHECK(result.births == std::vector<TrackId>{3});
    CHECK(tracker.tracks()[1].misses() == 1);  // B
  }
}

TEST_CASE("the paper's cost ignores the detection covariance; the innovation cost does not") {
  // One track (variance 0.011 after predict) and a detection 0.3 m away with variance 0.01:
  // paper cost 0.09/0.011 = 8.2 > 7.81 (a new track); innovation 0.09/0.021 = 4.3 (associated).
  for (auto cost : {agrimot::CostModel::paper, agrimot::CostModel::innovation}) {
    auto config = paper_n0();
    config.cost = cost;
    agrimot::Tracker3d tracker(config);
    tracker.step({detection_at(0, 0, 1, kBirthVar)}, 0.0);
    const auto result = tracker.step({detection_at(0.3, 0, 1, kBirthVar)}, 1.0);
    const bool associated = result.detection_track[0] == 1;
    CHECK(associated == (cost == agrimot::CostModel::innovation));
  }
}

TEST_CASE("pairs of different labels are never associated") {
  agrimot::Tracker3d tracker(paper_n0());
  tracker.step({detection_at(0, 0, 1, 1e-4, 0)}, 0.0);
  const auto result = tracker.step({detection_at(0, 0, 1, 1e-4, 1)}, 1.0);
  CHECK(result.detection_track[0] == 2);
  REQUIRE(tracker.tracks().size() == 2);
  CHECK(tracker.tracks()[1].label() == 1);
}

TEST_CASE("an associated detection is fused as the product of the two Gaussians") {
  auto config = paper_n0();
  config.process_noise = 0;
  agrimot::Tracker3d tracker(config);
  Eigen::Matrix3d r1;
  r1 << 4e-4, 1e-4, 0, 1e-4, 2e-4, 0, 0, 0, 1e-4;
  Eigen::Matrix3d r2 = Eigen::Vector3d(1e-4, 3e-4, 2e-4).asDiagonal();
  const Eigen::Vector3d m1(0.01, 0.6, 1.0);
  const Eigen::Vector3d m2(0.02, 0.59, 1.01);
  agrimot::Detection3d d1 = detection_at(0, 0, 0, 1);
  d1.position = {m1, r1};
  agrimot::Detection3d d2 = d1;
  d2.position = {m2, r2};
  tracker.step({d1}, 0.0);
  tracker.step({d2}, 1.0);
  const Eigen::Matrix3d cov = (r1.inverse() + r2.inverse()).inverse();
  const Eigen::Vector3d mean = cov * (r1.inverse() * m1 + r2.inverse() * m2);
  const auto p = tracker.tracks().at(0).position();
  CHECK((p.mean - mean).norm() < 1e-12);
  CHECK((p.cov - cov).norm() < 1e-15);
}

TEST_CASE("the recovery pass matches a leftover detection to a free track, not a new track") {
  // recommended: innovation cost, gate χ²(0.99) = 11.34, recovery gate χ²(0.9999) = 21.11.
  // Track variance after birth 1e-4 (above the 1e-6 floor) + q 1e-7 = 1.001e-4; detection
  // variance 1e-4, so S = 2.001e-4 and a detection dx away costs dx² / 2.001e-4.
  auto config = agrimot::TrackerConfig::recommended();
  config.n_init = 0;
  const double s = 2.001e-4;
  const double dx = std::sqrt(14.0 * s);  // cost 14: outside the gate, inside the recovery gate
  SECTION("a free track takes it in the second pass") {
    agrimot::Tracker3d tracker(config);
    tracker.step({detection_at(0, 0, 1, 1e-4)}, 0.0);
    const auto result = tracker.step({detection_at(dx, 0, 1, 1e-4)}, 1.0);
    CHECK(result.detection_track == std::vector<TrackId>{1});
    CHECK(result.births.empty());
  }
  SECTION("a confident pair is never traded for cardinality in the recovery pass") {
    // A at 0, B at +sqrt(15 s); d1 at 0 (A-d1 cost 0, B-d1 cost 15), d2 at -sqrt(15 s)
    // (A-d2 cost 15, B-d2 cost 60). One pass with the wide gate would match both detections as
    // {A-d2, B-d1} (30); the first pass fixes A-d1, and d2 is beyond B's recovery gate: a birth.
    const double x15 = std::sqrt(15.0 * s);
    agrimot::Tracker3d tracker(config);
    tracker.step({detection_at(0, 0, 1, 1e-4), detection_at(x15, 0, 1, 1e-4)}, 0.0);
    const auto result =
        tracker.step({detection_at(0, 0, 1, 1e-4), detection_at(-x15, 0, 1, 1e-4)}, 1.0);
    CHECK(result.detection_track == std::vector<TrackId>{1, 3});
    CHECK(tracker.tracks()[1].misses() == 1);  // B
  }
  SECTION("beyond the recovery gate a new track starts") {
    agrimot::Tracker3d tracker(config);
    tracker.step({detection_at(0, 0, 1, 1e-4)}, 0.0);
    const auto result = tracker.step({detection_at(std::sqrt(22.0 * s), 0, 1, 1e-4)}, 1.0);
    CHECK(result.births == std::vector<TrackId>{2});
  }
  SECTION("without the recovery pass the rejected true association starts a duplicate") {
    config.recovery_gate = 0;
    agrimot::Tracker3d tracker(config);
    tracker.step({detection_at(0, 0, 1, 1e-4)}, 0.0);
    const auto result = tracker.step({detection_at(dx, 0, 1, 1e-4)}, 1.0);
    CHECK(result.births == std::vector<TrackId>{2});
  }
}

TEST_CASE("the covariance floor keeps a static track from becoming over-confident") {
  auto config = agrimot::TrackerConfig::recommended();
  agrimot::Tracker3d tracker(config);
  for (int frame = 0; frame < 200; ++frame) tracker.step({detection_at(0, 0, 1, 1e-6)}, frame);
  const Eigen::Matrix3d cov = tracker.tracks().at(0).position().cov;
  // Without the floor 200 updates at 1e-6 would leave about sqrt(q R) = 3e-7; the floor is 1e-6.
  CHECK(cov.diagonal().minCoeff() == Approx(1e-6).epsilon(1e-9));
  CHECK(cov.diagonal().maxCoeff() == Approx(1e-6).epsilon(1e-9));
}

TEST_CASE("the covariance floor raises only the eigenvalues below it") {
  auto config = agrimot::TrackerConfig::recommended();
  config.n_init = 0;
  SECTION("all of them: the covariance becomes the floor times the identity, exactly") {
    agrimot::Tracker3d tracker(config);
    tracker.step({detection_at(0, 0, 1, 1e-8)}, 0.0);
    CHECK(tracker.tracks().at(0).position().cov == 1e-6 * Eigen::Matrix3d::Identity());
  }
  SECTION("one of them, along an axis tilted in the x-y plane") {
    // R = V diag(4e-6, 1e-8, 2e-6) Vᵀ with V the rotation by 30° about z; the floor lifts the
    // middle eigenvalue to 1e-6 and keeps the eigenvectors: V diag(4e-6, 1e-6, 2e-6) Vᵀ, whose
    // x-y block is [[c² 4e-6 + s² 1e-6, c s (4e-6 - 1e-6)], [., s² 4e-6 + c² 1e-6]] with
    // c = cos 30° = √3/2, s = 1/2: [[3.25e-6, 1.299038e-6], [., 1.75e-6]].
    const double c = std::sqrt(3.0) / 2;
    const double s = 0.5;
    Eigen::Matrix3d V;
    V << c, -s, 0, s, c, 0, 0, 0, 1;
    agrimot::Detection3d d = detection_at(0, 0, 1, 1);
    d.position.cov = V * Eigen::Vector3d(4e-6, 1e-8, 2e-6).asDiagonal() * V.transpose();
    agrimot::Tracker3d tracker(config);
    tracker.step({d}, 0.0);
    Eigen::Matrix3d expected;
    expected << 3.25e-6, std::sqrt(3.0) / 4 * 3e-6, 0, std::sqrt(3.0) / 4 * 3e-6, 1.75e-6, 0, 0, 0,
        2e-6;
    const Eigen::Matrix3d cov = tracker.tracks().at(0).position().cov;
    CHECK((cov - expected).cwiseAbs().maxCoeff() <= 1e-18);
  }
}
