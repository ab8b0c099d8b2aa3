// TrackerConfig::max_pairs_per_frame: a frame beyond the limit is solved exactly over the pairs
// the documented degradation keeps (each track's k cheapest, then each detection's k cheapest of
// those, k halved while a component's dense matrix exceeds the limit), checked against brute
// force over a plain re-implementation of that rule; and 20,000 co-located detections, whose
// 4 x 10^8 gated pairs would take about 6 GB, stay within a bounded memory.
#include <catch2/catch.hpp>

#include <Eigen/Cholesky>
#include <algorithm>
#include <chrono>
#include <cstddef>
#include <map>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include <sys/resource.h>

#include <agrimot/track/tracker.hpp>

#include "../assign/reference_assignment.hpp"
#include "test_detections.hpp"

namespace pair_limit {

/// A gated pair (track index, detection index) and its cost.
struct Candidate {
  int track;
  int detection;
  double cost;
};

/// Each group's (track or detection) k cheapest candidates; ties to the lower other index, which
/// is the lower detection index or the lower track id (ids are in track order here).
std::vector<Candidate> keep_cheapest(const std::vector<Candidate>& all, bool by_track,
                                     std::size_t k) {
  std::map<int, std::vector<Candidate>> groups;
  for (const Candidate& c : all) groups[by_track ? c.track : c.detection].push_back(c);
  std::vector<Candidate> kept;
  for (auto& [key, list] : groups) {
    std::sort(list.begin(), list.end(), [&](const Candidate& a, const Candidate& b) {
      if (a.cost != b.cost) return a.cost < b.cost;
      return by_track ? a.detection < b.detection : a.track < b.track;
    });
    for (std::size_t i = 0; i < list.size() && i < k; ++i) kept.push_back(list[i]);
  }
  return kept;
}

/// The most cells, rows x (columns + rows), of a connected component of the candidates, by
/// repeated relabelling to the smallest label of a neighbour.
std::size_t largest_component_cells(const std::vector<Candidate>& pairs, int tracks, int dets) {
  std::vector<int> label(static_cast<std::size_t>(tracks + dets));
  for (std::size_t x = 0; x < label.size(); ++x) label[x] = static_cast<int>(x);
  for (bool changed = true; changed;) {
    changed = false;
    for (const Candidate& c : pairs) {
      int& a = label[static_cast<std::size_t>(c.track)];
      int& b = label[static_cast<std::size_t>(tracks + c.detection)];
      if (a != b) {
        a = b = std::min(a, b);
        changed = true;
      }
    }
  }
  std::map<int, std::pair<std::set<int>, std::set<int>>> members;
  for (const Candidate& c : pairs) {
    auto& m = members[label[static_cast<std::size_t>(c.track)]];
    m.first.insert(c.track);
    m.second.insert(c.detection);
  }
  std::size_t most = 0;
  for (const auto& [l, m] : members) {
    most = std::max(most, m.first.size() * (m.second.size() + m.first.size()));
  }
  return most;
}

/// The pairs the documented degradation keeps of `all` under `limit`.
std::vector<Candidate> degraded(const std::vector<Candidate>& all, std::size_t limit, int tracks,
                                int dets) {
  if (all.size() <= limit) return all;
  std::set<int> busy;
  for (const Candidate& c : all) busy.insert(c.track);
  for (std::size_t k = std::max<std::size_t>(1, limit / busy.size());; k /= 2) {
    const std::vector<Candidate> kept = keep_cheapest(keep_cheapest(all, true, k), false, k);
    if (k == 1 || largest_component_cells(kept, tracks, dets) <= limit) return kept;
  }
}

}  // namespace pair_limit

TEST_CASE("max_pairs_per_frame: beyond the limit the frame is the optimum over the kept pairs",
          "[track][limits]") {
  std::mt19937_64 rng(15);
  std::uniform_real_distribution<double> jitter(-0.01, 0.01);
  std::uniform_int_distribution<int> small(1, 3);
  const double var = 1e-4;
  int limited_frames = 0;
  for (int trial = 0; trial < 300; ++trial) {
    agrimot::TrackerConfig config = agrimot::TrackerConfig::paper();
    config.max_pairs_per_frame = std::uniform_int_distribution<std::size_t>(1, 16)(rng);
    agrimot::Tracker3d tracker(config);
    // Two clusters 1 m apart, up to 3 tracks and 4 detections each: every pair within a cluster
    // passes the gate (reach about 9 cm), none across.
    std::vector<agrimot::Detection3d> first, second;
    for (int cluster = 0; cluster < 2; ++cluster) {
      const double x0 = cluster;
      for (int i = small(rng); i > 0; --i) {
        first.push_back(agrimot::test::detection_at(x0 + jitter(rng), jitter(rng), 0, var));
      }
      for (int j = small(rng) + (trial % 2); j > 0; --j) {
        second.push_back(agrimot::test::detection_at(x0 + jitter(rng), jitter(rng), 0, var));
      }
    }
    tracker.step(first, 0.0);
    const int tracks = static_cast<int>(tracker.tracks().size());
    const int dets = static_cast<int>(second.size());
    REQUIRE(tracks == static_cast<int>(first.size()));

    // The paper's cost d' P^-1 d, P the track's covariance plus one step of process noise.
    std::vector<pair_limit::Candidate> all;
    Eigen::MatrixXd cost = Eigen::MatrixXd::Constant(tracks, dets, agrimot_test::inf);
    for (int i = 0; i < tracks; ++i) {
      const auto& state = tracker.tracks()[static_cast<std::size_t>(i)].state();
      const Eigen::Matrix3d P = state.cov + config.process_noise * Eigen::Matrix3d::Identity();
      const Eigen::LDLT<Eigen::Matrix3d> ldlt(P);
      for (int j = 0; j < dets; ++j) {
        const Eigen::Vector3d d = second[static_cast<std::size_t>(j)].position.mean - state.mean;
        const double c = d.dot(ldlt.solve(d));
        if (c <= config.gate) all.push_back({i, j, c});
      }
    }
    const std::vector<pair_limit::Candidate> kept =
        pair_limit::degraded(all, config.max_pairs_per_frame, tracks, dets);
    for (const pair_limit::Candidate& c : kept) cost(c.track, c.detection) = c.cost;
    const agrimot_test::Optimum best = agrimot_test::brute_force(cost);
    limited_frames += all.size() > config.max_pairs_per_frame ? 1 : 0;

    const agrimot::FrameResult result = tracker.step(second, 1.0);
    int matched = 0;
    double total = 0;
    for (int j = 0; j < dets; ++j) {
      const agrimot::TrackId id = result.detection_track[static_cast<std::size_t>(j)];
      if (id > static_cast<agrimot::TrackId>(tracks)) continue;  // born on this frame
      const int i = static_cast<int>(id) - 1;                    // ids 1, 2, ... in birth order
      INFO("trial " << trial << ": track " << i << ", detection " << j);
      REQUIRE(cost(i, j) < agrimot_test::inf);  // a kept pair
      ++matched;
      total += cost(i, j);
    }
    INFO("trial " << trial << ", limit " << config.max_pairs_per_frame << ", " << all.size()
                  << " pairs, " << kept.size() << " kept");
    REQUIRE(matched == best.pairs);
    REQUIRE(total == Approx(best.cost).epsilon(1e-9).margin(1e-12));
  }
  CHECK(limited_frames > 150);  // most trials are beyond their limit
}

namespace pair_limit {

/// Two frames of `n` detections within 1 mm of one point, all in every gate: n² pairs. Checks
/// that the second frame's assignment is valid and that the peak memory grows by less than
/// `bound_mib`.
void colocated_frames(int n, std::size_t max_pairs, double bound_mib) {
  const auto peak_kib = [] {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return static_cast<double>(usage.ru_maxrss);
  };
  std::mt19937_64 rng(20000);
  std::uniform_real_distribution<double> jitter(-0.001, 0.001);
  const auto frame = [&] {
    std::vector<agrimot::Detection3d> detections;
    for (int j = 0; j < n; ++j) {
      detections.push_back(
          agrimot::test::detection_at(jitter(rng), jitter(rng), 1 + jitter(rng), 1e-4));
    }
    return detections;
  };
  agrimot::TrackerConfig config = agrimot::TrackerConfig::paper();
  config.max_pairs_per_frame = max_pairs;
  agrimot::Tracker3d tracker(config);
  tracker.step(frame(), 0.0);
  const std::vector<agrimot::Detection3d> second = frame();
  const double before = peak_kib();
  const auto start = std::chrono::steady_clock::now();
  const agrimot::FrameResult result = tracker.step(second, 0.1);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double grown_mib = (peak_kib() - before) / 1024;
  // Each detection continues a track of its own (ids 1 to n) or starts one.
  const std::set<agrimot::TrackId> ids(result.detection_track.begin(),
                                       result.detection_track.end());
  CHECK(ids.size() == second.size());
  const std::size_t matched = second.size() - result.births.size();
  INFO(matched << " of " << n << " detections matched in " << seconds << " s, peak memory grew by "
               << grown_mib << " MiB");
  CHECK(matched > static_cast<std::size_t>(n) / 4);
  CHECK(grown_mib < bound_mib);
}

}  // namespace pair_limit

TEST_CASE("gated_pairs_memory_bomb: 2,000 co-located detections within a 2^16-pair limit",
          "[track][limits]") {
  // 4 x 10^6 pairs, about 160 MB unlimited (pairs, solver entries, one dense component).
  pair_limit::colocated_frames(2000, std::size_t{1} << 16, 32);
}

// About 8 s of CPU optimised without instrumentation (every one of the 4 x 10^8 pairs is costed
// once), so not in CI: run with the tag [.limits].
TEST_CASE("gated_pairs_memory_bomb: 20,000 co-located detections stay under 1 GB",
          "[.limits][track]") {
  pair_limit::colocated_frames(20000, agrimot::TrackerConfig::default_max_pairs_per_frame, 1024);
}

TEST_CASE("max_pairs_per_frame: 0 is rejected", "[track][limits]") {
  agrimot::TrackerConfig config = agrimot::TrackerConfig::paper();
  config.max_pairs_per_frame = 0;
  CHECK_THROWS_AS(agrimot::Tracker3d(config), agrimot::InvalidArgument);
  config.max_pairs_per_frame = 1;
  CHECK_NOTHROW(agrimot::Tracker3d(config));
}
