// match_fruits: one-to-one 3D matching of tracks to fruit centres, checked on hand-made scenes.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "agrimot/core/error.hpp"
#include "experiment/fruit_matching.hpp"

using agrimot::match_fruits;
using Eigen::Vector3d;

TEST_CASE("match_fruits pairs each track with its nearest free fruit within the gate",
          "[experiment]") {
  const std::vector<Vector3d> tracks{{0, 0, 0}, {0.1, 0, 0}, {1, 1, 1}};
  const std::vector<Vector3d> fruits{{0.1, 0.02, 0}, {0.01, 0, 0}};
  const auto m = match_fruits(tracks, fruits, 0.05);
  CHECK(m.track_to_fruit == std::vector<int>{1, 0, -1});
  CHECK(m.fruit_to_track == std::vector<int>{1, 0});
  REQUIRE(m.pairs == 2);
  CHECK(m.mean_error == Approx((0.01 + 0.02) / 2).margin(1e-15));
}

TEST_CASE("match_fruits leaves pairs beyond the gate unmatched", "[experiment]") {
  const auto m = match_fruits({{0, 0, 0}}, {{0.03, 0.04, 0}}, 0.049);  // 5 cm apart
  CHECK(m.pairs == 0);
  CHECK(m.track_to_fruit == std::vector<int>{-1});
  CHECK(m.fruit_to_track == std::vector<int>{-1});
  CHECK(std::isnan(m.mean_error));
  CHECK(match_fruits({{0, 0, 0}}, {{0.03, 0.04, 0}}, 0.051).pairs == 1);
}

TEST_CASE("match_fruits prefers more pairs to a shorter single pair", "[experiment]") {
  // Track A is 1 cm from fruit 1 and 4 cm from fruit 2; track B is 3 cm from fruit 1 only. The
  // greedy pair A-1 would leave B alone; the matching takes A-2 and B-1: (4 + 3) / 2 cm.
  const std::vector<Vector3d> tracks{{0, 0, 0}, {0.04, 0, 0}};
  const std::vector<Vector3d> fruits{{0.01, 0, 0}, {-0.04, 0, 0}};
  const auto m = match_fruits(tracks, fruits, 0.045);
  CHECK(m.track_to_fruit == std::vector<int>{1, 0});
  CHECK(m.mean_error == Approx(0.035).margin(1e-15));
}

TEST_CASE("match_fruits handles empty sides and rejects bad input", "[experiment]") {
  CHECK(match_fruits({}, {{0, 0, 0}}, 0.05).fruit_to_track == std::vector<int>{-1});
  CHECK(match_fruits({{0, 0, 0}}, {}, 0.05).track_to_fruit == std::vector<int>{-1});
  CHECK_THROWS_AS(match_fruits({{0, 0, 0}}, {{0, 0, 0}}, 0), agrimot::InvalidArgument);
  CHECK_THROWS_AS(match_fruits({{NAN, 0, 0}}, {{0, 0, 0}}, 0.05), agrimot::InvalidArgument);
}
