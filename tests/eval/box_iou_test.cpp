// agrimot::iou follows TrackEval's _calculate_box_ious: corners x + w, y + h; a box of area
// <= machine epsilon, or a union <= epsilon, gives IoU 0. Expected values are hand-computed.
#include <catch2/catch.hpp>

#include "agrimot/core/box.hpp"

using agrimot::Boxd;

TEST_CASE("iou of identical boxes is exactly 1", "[eval][iou]") {
  const Boxd a{3.25, 7.5, 12.125, 40.0};
  CHECK(agrimot::iou(a, a) == 1.0);
}

TEST_CASE("iou of partly overlapping boxes is intersection over union", "[eval][iou]") {
  // [0,10]x[0,10] and [5,15]x[0,10]: intersection 50, union 150.
  CHECK(agrimot::iou(Boxd{0, 0, 10, 10}, Boxd{5, 0, 10, 10}) == Approx(1.0 / 3.0).epsilon(1e-15));
  // A 6x10 box inside a 10x10 one: 60 / 100, the same double as the literal 0.6.
  CHECK(agrimot::iou(Boxd{0, 0, 10, 10}, Boxd{0, 0, 6, 10}) == 0.6);
}

TEST_CASE("iou of disjoint or touching boxes is 0", "[eval][iou]") {
  CHECK(agrimot::iou(Boxd{0, 0, 10, 10}, Boxd{20, 20, 5, 5}) == 0.0);
  CHECK(agrimot::iou(Boxd{0, 0, 10, 10}, Boxd{10, 0, 10, 10}) == 0.0);
}

TEST_CASE("iou with a zero-area box is 0, even inside the other box", "[eval][iou]") {
  CHECK(agrimot::iou(Boxd{0, 0, 10, 10}, Boxd{2, 2, 0, 5}) == 0.0);
  CHECK(agrimot::iou(Boxd{2, 2, 5, 0}, Boxd{0, 0, 10, 10}) == 0.0);
  CHECK(agrimot::iou(Boxd{2, 2, 0, 0}, Boxd{2, 2, 0, 0}) == 0.0);
  // Area 1e-18 is below machine epsilon: treated as empty.
  CHECK(agrimot::iou(Boxd{0, 0, 1e-9, 1e-9}, Boxd{0, 0, 1e-9, 1e-9}) == 0.0);
}
