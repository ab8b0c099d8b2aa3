// CLEAR-MOT with TrackEval's conventions, on hand-computed sequences.
#include <catch2/catch.hpp>

#include "agrimot/eval/clear_mot.hpp"
#include "sequence_builder.hpp"

using agrimot::ClearResult;
using agrimot::evaluate_clear;
using agrimot::test::sequence;

TEST_CASE("CLEAR of perfect tracking", "[eval][clear]") {
  const auto seq = sequence({{1, 1, 0, 0, 10, 10}, {1, 2, 50, 0, 10, 20}, {2, 1, 1, 0, 10, 10}},
                            {{1, 7, 0, 0, 10, 10}, {1, 9, 50, 0, 10, 20}, {2, 7, 1, 0, 10, 10}});
  const ClearResult c = evaluate_clear(seq);
  CHECK(c.tp == 3);
  CHECK(c.fp == 0);
  CHECK(c.fn == 0);
  CHECK(c.idsw == 0);
  CHECK(c.mt == 2);
  CHECK(c.frag == 0);
  CHECK(c.mota() == 1.0);
  CHECK(c.motp() == 1.0);
}

TEST_CASE("CLEAR of an empty tracker", "[eval][clear]") {
  const auto seq = sequence({{1, 1, 0, 0, 10, 10}, {2, 1, 0, 0, 10, 10}, {2, 2, 20, 0, 5, 5}}, {});
  const ClearResult c = evaluate_clear(seq);
  CHECK(c.fn == 3);
  CHECK(c.tp == 0);
  CHECK(c.ml == 2);
  CHECK(c.mota() == 0.0);
  CHECK(c.motp() == 0.0);
}

TEST_CASE("CLEAR without ground truth: MOTA is -FP, the (TP+FN) guard being max(1, .)",
          "[eval][clear]") {
  const auto seq = sequence({}, {{1, 4, 0, 0, 10, 10}, {2, 4, 0, 0, 10, 10}});
  const ClearResult c = evaluate_clear(seq);
  CHECK(c.fp == 2);
  CHECK(c.mota() == -2.0);
}

TEST_CASE("CLEAR of one ID switch", "[eval][clear]") {
  const auto seq = sequence(
      {{1, 1, 0, 0, 10, 10}, {2, 1, 0, 0, 10, 10}, {3, 1, 0, 0, 10, 10}, {4, 1, 0, 0, 10, 10}},
      {{1, 10, 0, 0, 10, 10}, {2, 10, 0, 0, 10, 10}, {3, 20, 0, 0, 10, 10}, {4, 20, 0, 0, 10, 10}});
  const ClearResult c = evaluate_clear(seq);
  CHECK(c.tp == 4);
  CHECK(c.idsw == 1);
  CHECK(c.mota() == 0.75);  // (4 - 0 - 1) / 4
  CHECK(c.moda() == 1.0);
  CHECK(c.frag == 0);  // the object stays tracked, only its id changes
  CHECK(c.mt == 1);
}

TEST_CASE("CLEAR keeps an ongoing match before a higher IoU", "[eval][clear]") {
  // Frame 2: tracker 5 continues the frame-1 match with IoU 0.6, tracker 6 offers IoU 0.9.
  const auto seq = sequence({{1, 1, 0, 0, 10, 10}, {2, 1, 0, 0, 10, 10}},
                            {{1, 5, 0, 0, 10, 10}, {2, 5, 0, 0, 6, 10}, {2, 6, 0, 0, 9, 10}});
  const ClearResult c = evaluate_clear(seq);
  CHECK(c.idsw == 0);
  CHECK(c.tp == 2);
  CHECK(c.fp == 1);
  CHECK(c.motp() == Approx(0.8).margin(1e-15));  // (1 + 0.6) / 2
}

TEST_CASE("CLEAR counts MT / PT / ML at 0.8 and 0.2 and fragmentations", "[eval][clear]") {
  // Four objects in frames 1-5, far apart. Object 1: tracker 10 in frames 1, 2, 4, 5 (ratio 0.8:
  // PT, two runs: Frag 1), frame 3 holds only a far-away FP. Object 2: tracker 20 then 21 (MT,
  // one ID switch). Object 3: tracker 30 in frame 1 only, IoU 0.6 (ratio 0.2: PT). Object 4:
  // never (ML).
  std::vector<agrimot::test::Row> gt, tr;
  for (std::size_t t = 1; t <= 5; ++t) {
    for (std::int64_t id = 1; id <= 4; ++id) gt.push_back({t, id, 100.0 * double(id), 0, 10, 10});
    if (t != 3) tr.push_back({t, 10, 100, 0, 10, 10});
    tr.push_back({t, t <= 3 ? 20 : 21, 200, 0, 10, 10});
  }
  tr.push_back({3, 99, 900, 900, 10, 10});
  tr.push_back({1, 30, 300, 0, 6, 10});
  const ClearResult c = evaluate_clear(sequence(gt, tr));
  CHECK(c.tp == 10);
  CHECK(c.fp == 1);
  CHECK(c.fn == 10);
  CHECK(c.idsw == 1);
  CHECK(c.mt == 1);
  CHECK(c.pt == 2);
  CHECK(c.ml == 1);
  CHECK(c.frag == 1);
  CHECK(c.mota() == Approx(0.4).margin(1e-15));   // (10 - 1 - 1) / 20
  CHECK(c.moda() == Approx(0.45).margin(1e-15));  // (10 - 1) / 20
  CHECK(c.motp() == Approx(0.96).margin(1e-15));  // (9 + 0.6) / 10
}

TEST_CASE("CLEAR: a frame without tracker boxes does not interrupt a trajectory", "[eval][clear]") {
  // TrackEval's "previous timestep" skips frames in which either side has no boxes.
  const std::vector<agrimot::test::Row> gt = {
      {1, 1, 0, 0, 10, 10}, {2, 1, 0, 0, 10, 10}, {3, 1, 0, 0, 10, 10}};
  const ClearResult gap =
      evaluate_clear(sequence(gt, {{1, 10, 0, 0, 10, 10}, {3, 10, 0, 0, 10, 10}}));
  CHECK(gap.frag == 0);
  CHECK(gap.fn == 1);
  CHECK(gap.pt == 1);  // 2 of 3 frames
  const ClearResult fp = evaluate_clear(
      sequence(gt, {{1, 10, 0, 0, 10, 10}, {2, 99, 500, 500, 10, 10}, {3, 10, 0, 0, 10, 10}}));
  CHECK(fp.frag == 1);
}

TEST_CASE("combine_clear sums the counts", "[eval][clear]") {
  ClearResult a, b;
  a.tp = 8;
  a.fn = 2;
  a.fp = 1;
  a.idsw = 1;
  a.iou_sum = 6;
  b.tp = 2;
  b.fn = 8;
  b.fp = 3;
  b.iou_sum = 1;
  const ClearResult c = agrimot::combine_clear({a, b});
  CHECK(c.mota() == Approx((10.0 - 4 - 1) / 20).margin(1e-15));
  CHECK(c.motp() == Approx(0.7).margin(1e-15));
}
