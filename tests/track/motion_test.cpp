// The tracker with a constant-velocity model follows a moving object under one id.
#include <catch2/catch.hpp>

#include <random>

#include <agrimot/track/tracker.hpp>

#include "test_detections.hpp"

TEST_CASE("a constant-velocity tracker follows an object moving at 0.2 m/s") {
  auto config = agrimot::TrackerConfig::recommended();
  config.n_init = 0;
  config.process_noise = 1e-4;  // white-acceleration spectral density, m²/s³
  agrimot::TrackerCv3d tracker(config);
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 0.002);
  for (int k = 0; k < 100; ++k) {
    const double t = 0.1 * k;
    const auto d =
        agrimot::test::detection_at(0.2 * t + noise(rng), noise(rng), 1.0 + noise(rng), 4e-6);
    const auto result = tracker.step({d}, t);
    REQUIRE(result.detection_track == std::vector<agrimot::TrackId>{1});
  }
  const auto& x = tracker.tracks().at(0).state().mean;
  CHECK(x(3) == Approx(0.2).margin(0.01));  // vx
  CHECK(std::abs(x(4)) < 0.01);
  CHECK(x(0) == Approx(0.2 * 9.9).margin(0.005));
}
