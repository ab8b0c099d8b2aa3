// Five fruits 4 cm apart, observed with 5 mm noise and 20 % misses over 100 frames (several seeds).
#include <catch2/catch.hpp>

#include <map>
#include <random>
#include <set>

#include <agrimot/track/tracker.hpp>

#include "test_detections.hpp"

namespace {

struct Outcome {
  std::size_t confirmed = 0;
  std::size_t live = 0;
  /// Per fruit, every confirmed track its detections went to over the sequence (a tentative
  /// track that dies before confirmation never enters the world model).
  std::map<int, std::set<agrimot::TrackId>> ids_of_fruit;
};

Outcome run(const agrimot::TrackerConfig& config, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 0.005);
  std::bernoulli_distribution missed(0.2);
  agrimot::Tracker3d tracker(config);
  Outcome outcome;
  for (int frame = 0; frame < 100; ++frame) {
    std::vector<agrimot::Detection3d> detections;
    std::vector<int> fruit_of_detection;
    for (int fruit = 0; fruit < 5; ++fruit) {
      if (missed(rng)) continue;
      const double x = 0.04 * fruit + noise(rng);
      detections.push_back(
          agrimot::test::detection_at(x, 0.6 + noise(rng), 1.0 + noise(rng), 0.005 * 0.005));
      fruit_of_detection.push_back(fruit);
    }
    const auto result = tracker.step(detections, 0.1 * frame);
    for (std::size_t j = 0; j < detections.size(); ++j) {
      const auto* track = tracker.find(result.detection_track[j]);
      if (track != nullptr && track->confirmed()) {
        outcome.ids_of_fruit[fruit_of_detection[j]].insert(track->id());
      }
    }
  }
  outcome.confirmed = tracker.confirmed_count();
  outcome.live = tracker.tracks().size();
  return outcome;
}

}  // namespace

TEST_CASE("five close fruits end as exactly five confirmed tracks under both presets") {
  for (unsigned seed = 1; seed <= 10; ++seed) {
    CAPTURE(seed);
    CHECK(run(agrimot::TrackerConfig::paper(), seed).confirmed == 5);
    CHECK(run(agrimot::TrackerConfig::recommended(), seed).confirmed == 5);
  }
}

TEST_CASE("under recommended every fruit keeps one id throughout") {
  for (unsigned seed = 1; seed <= 10; ++seed) {
    CAPTURE(seed);
    const Outcome outcome = run(agrimot::TrackerConfig::recommended(), seed);
    std::set<agrimot::TrackId> all;
    for (const auto& [fruit, ids] : outcome.ids_of_fruit) {
      CAPTURE(fruit);
      CHECK(ids.size() == 1);
      all.insert(ids.begin(), ids.end());
    }
    CHECK(all.size() == 5);  // and no two fruits share one
  }
}
