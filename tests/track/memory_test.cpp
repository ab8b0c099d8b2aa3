// Memory per track of the world model: the Track itself plus what the tracker keeps of it (slot,
// spatial index, agenda), measured on a row of 6,000 confirmed tracks; at most 300 bytes.
#include <catch2/catch.hpp>

#include <random>

#include <agrimot/track/tracker.hpp>

#include "test_detections.hpp"

TEST_CASE("a static track of a large world model costs at most 300 bytes") {
  using Track = agrimot::Tracker3d::TrackType;
  // mean, covariance, box, score, three frame numbers, label, hits, run, status.
  static_assert(sizeof(Track) <= 192, "Track has grown");

  // 6,000 fruit along a 0.4 m deep, 1 m high row of 30 m; the camera's 1.5 m view moves 0.75 m
  // per frame, so each fruit is seen on two frames and confirmed.
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Eigen::Vector3d> fruit;
  for (int i = 0; i < 6000; ++i) fruit.emplace_back(30 * unit(rng), 0.4 * unit(rng), unit(rng));
  agrimot::Tracker3d tracker(agrimot::TrackerConfig::recommended());
  for (int f = 0; f * 0.75 < 31.5; ++f) {
    std::vector<agrimot::Detection3d> detections;
    for (const auto& p : fruit) {
      if (std::abs(p.x() - f * 0.75) <= 0.75) {
        detections.push_back(agrimot::test::detection_at(p.x(), p.y(), p.z(), 1e-6));
      }
    }
    tracker.step(detections, 0.1 * f);
  }
  REQUIRE(tracker.confirmed_count() == 6000);
  const double per_track = static_cast<double>(sizeof(Track)) + tracker.index_bytes_per_track();
  INFO("sizeof(Track) = " << sizeof(Track) << ", index " << tracker.index_bytes_per_track()
                          << " bytes per track");
  CHECK(tracker.index_bytes_per_track() > 56);  // the index record alone
  CHECK(per_track <= 300);
}
