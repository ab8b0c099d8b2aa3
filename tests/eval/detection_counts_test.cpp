// Detection precision / recall at IoU 0.5 with one-to-one matching, and RD / NSF.
#include <catch2/catch.hpp>

#include "agrimot/eval/camera_counts.hpp"
#include "agrimot/eval/detection_counts.hpp"

using agrimot::Boxd;
using agrimot::DetectionCounts;

TEST_CASE("detections match ground truth one to one at IoU >= 0.5", "[eval][detection]") {
  // d1 covers g1 exactly, d2 is half of g1 (IoU 0.5), d3 overlaps g2 with IoU 70/130, d4 is far.
  const std::vector<Boxd> gt = {{0, 0, 10, 10}, {100, 0, 10, 10}};
  const std::vector<Boxd> det = {{0, 0, 10, 10}, {0, 0, 10, 5}, {103, 0, 10, 10}, {500, 0, 5, 5}};
  const DetectionCounts c = agrimot::match_detections(gt, det);
  CHECK(c.tp == 2);  // g1 takes only one of d1, d2
  CHECK(c.fp == 2);
  CHECK(c.fn == 0);
  CHECK(c.precision() == 0.5);
  CHECK(c.recall() == 1.0);
}

TEST_CASE("IoU of exactly 0.5 is a match, just below is not", "[eval][detection]") {
  CHECK(agrimot::match_detections({{0, 0, 10, 10}}, {{0, 0, 10, 5}}).tp == 1);
  const DetectionCounts below = agrimot::match_detections({{0, 0, 10, 10}}, {{0, 0, 10, 4.9}});
  CHECK(below.tp == 0);
  CHECK(below.fp == 1);
  CHECK(below.fn == 1);
}

TEST_CASE("precision and recall of nothing are 0", "[eval][detection]") {
  const DetectionCounts none = agrimot::match_detections({}, {});
  CHECK(none.precision() == 0.0);
  CHECK(none.recall() == 0.0);
  CHECK(agrimot::match_detections({{0, 0, 1, 1}}, {}).fn == 1);
  CHECK(agrimot::match_detections({}, {{0, 0, 1, 1}}).fp == 1);
}

TEST_CASE("RD and NSF are percentages of the detections", "[eval][camera]") {
  const agrimot::CameraCounts c{200, 5, 100};
  CHECK(c.rd() == 2.5);
  CHECK(c.nsf() == 50.0);
  CHECK(agrimot::CameraCounts{}.rd() == 0.0);
}
