// MPE / MAPE (paper, eqs. 3-4) and the actual counts they compare against.
#include <catch2/catch.hpp>
#include <cmath>

#include "agrimot/core/error.hpp"
#include "agrimot/eval/counting.hpp"
#include "sequence_builder.hpp"

TEST_CASE("count errors average the per-frame percentage errors", "[eval][counting]") {
  // Frame 1 has A = 0 and is left out; then (A - P) / A = 0, 0.25, -0.2.
  const agrimot::CountErrors e = agrimot::count_errors({0, 2, 4, 5}, {1, 2, 3, 6});
  CHECK(e.frames == 3);
  CHECK(e.mpe == Approx(100.0 * 0.05 / 3).margin(1e-12));
  CHECK(e.mape == Approx(100.0 * 0.45 / 3).margin(1e-12));
}

TEST_CASE("count errors without any actual object are undefined", "[eval][counting]") {
  const agrimot::CountErrors e = agrimot::count_errors({0, 0}, {1, 0});
  CHECK(e.frames == 0);
  CHECK(std::isnan(e.mape));
  CHECK(std::isnan(e.mpe));
}

TEST_CASE("count errors reject bad input", "[eval][counting]") {
  CHECK_THROWS_AS(agrimot::count_errors({1, 2}, {1}), agrimot::InvalidArgument);
  CHECK_THROWS_AS(agrimot::count_errors({1}, {-1}), agrimot::InvalidArgument);
}

TEST_CASE("the actual count of a frame is the objects seen up to it", "[eval][counting]") {
  const agrimot::FrameBoxes gt = agrimot::test::frame_boxes({{1, 1, 0, 0, 1, 1},
                                                             {2, 1, 0, 0, 1, 1},
                                                             {2, 2, 5, 0, 1, 1},
                                                             {4, 3, 0, 0, 1, 1},
                                                             {4, 1, 0, 0, 1, 1}});
  CHECK(agrimot::seen_object_counts(gt) == std::vector<int>{1, 2, 2, 3});
}
