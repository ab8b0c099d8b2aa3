// Metrics on input whose per-frame matching has several optimal solutions: they must be the ones
// TrackEval reports, i.e. come from the matching SciPy's linear_sum_assignment picks.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "agrimot/eval/clear_mot.hpp"
#include "agrimot/eval/detection_counts.hpp"
#include "agrimot/eval/hota.hpp"
#include "sequence_builder.hpp"

using agrimot::test::Row;
using agrimot::test::sequence;

TEST_CASE("CLEAR on tied 10x10 boxes of a 5-pixel grid is TrackEval's", "[eval][clear][ties]") {
  // Only equal boxes reach IoU 0.5 here (a 5-pixel shift gives 1/3 or 1/7). Frames 1 and 3: two
  // equal ground-truth boxes, one tracker box equal to both; frame 4 likewise with tracker 1.
  // SciPy gives the shared box to ground truth 1 in frames 1, 3 and 4 (hand-traced, see
  // scipy_compatible_lsap_test.cpp: [[0, 1], [0, 1]] and [[1, 0], [1, 0]] of scores), so object 1
  // is tracked by 2, 2, then 1: one ID switch, one fragmentation, 3 of 4 frames; object 2 by 1 in
  // frame 2 only. The other optimal matchings give IDSW 3, MT 1, PT 0, ML 1, Frag 0. Expected
  // values derived so by hand and equal to TrackEval's CLEAR (transcribed in Python, run with
  // SciPy 1.10.1).
  const std::vector<Row> gt = {{1, 1, 0, 5, 10, 10}, {1, 2, 0, 5, 10, 10}, {2, 1, 0, 0, 10, 10},
                               {2, 2, 5, 5, 10, 10}, {3, 1, 5, 0, 10, 10}, {3, 2, 5, 0, 10, 10},
                               {4, 1, 0, 0, 10, 10}, {4, 2, 0, 0, 10, 10}};
  const std::vector<Row> tr = {{1, 1, 0, 0, 10, 10}, {1, 2, 0, 5, 10, 10}, {2, 1, 5, 5, 10, 10},
                               {2, 2, 0, 5, 10, 10}, {3, 1, 0, 5, 10, 10}, {3, 2, 5, 0, 10, 10},
                               {4, 1, 0, 0, 10, 10}, {4, 2, 5, 5, 10, 10}};
  const agrimot::ClearResult c = agrimot::evaluate_clear(sequence(gt, tr));
  CHECK(c.tp == 4);
  CHECK(c.fp == 4);
  CHECK(c.fn == 4);
  CHECK(c.idsw == 1);
  CHECK(c.mt == 0);
  CHECK(c.pt == 2);
  CHECK(c.ml == 0);
  CHECK(c.frag == 1);
  CHECK(c.mota() == -0.125);
  CHECK(c.motp() == 1.0);
}

TEST_CASE("HOTA on tied grid boxes is TrackEval's", "[eval][hota][ties]") {
  // Both ground-truth objects lie on the same box in each frame, so both rows of each frame's
  // score matrix are equal; every box pair has IoU 1/3. TrackEval (transcribed in Python, run
  // with SciPy 1.10.1) matches object 1 with tracker 1 in both frames and object 2 with tracker 2
  // in frame 1: AssA_α = (2 * 2/2 + 1 * 1/2) / 3 = 5/6 for α <= 1/3. The equally optimal
  // matchings 1-2, 2-1 in frame 1 and 1-1 in frame 2 would give 7/18. Expected values from that
  // run.
  const std::vector<Row> gt = {
      {1, 1, 0, 0, 10, 10}, {1, 2, 0, 0, 10, 10}, {2, 1, 5, 5, 10, 10}, {2, 2, 5, 5, 10, 10}};
  const std::vector<Row> tr = {{1, 1, 5, 0, 10, 10}, {1, 2, 0, 5, 10, 10}, {2, 1, 0, 5, 10, 10}};
  const agrimot::HotaResult h = agrimot::evaluate_hota(sequence(gt, tr));
  CHECK(h.tp[0] == 3);
  CHECK(h.tp[5] == 3);
  CHECK(h.tp[6] == 0);
  CHECK(h.ass_a[0] == Approx(0.8333333333333334).margin(1e-15));
  CHECK(agrimot::alpha_mean(h.ass_a) == Approx(0.2631578947368421).margin(1e-15));
  CHECK(agrimot::alpha_mean(h.hota()) == Approx(0.24965349948697732).margin(1e-15));
  CHECK(agrimot::alpha_mean(h.det_a()) == Approx(0.23684210526315788).margin(1e-15));
  CHECK(agrimot::alpha_mean(h.loc_a) == Approx(0.7894736842105263).margin(1e-15));
}

TEST_CASE("Detection matching breaks an IoU-sum tie as SciPy does", "[eval][ties]") {
  // IoU(g0, d0) = 1, IoU(g0, d1) = IoU(g1, d0) = 0.5, IoU(g1, d1) = 1/3 (below 0.5, not
  // matchable): one match of 1 and two matches of 0.5 both sum to 1. SciPy, traced by hand:
  // row 0 takes d0; row 1 reaches d0 (taken) at -0.5 and continues from row 0 to d1 at exactly
  // 0, which does not beat the 0 it already has from row 1: g1 keeps d1, a zero score. One TP.
  const std::vector<agrimot::Boxd> gt = {{0, 0, 10, 10}, {0, 0, 10, 20}};
  const std::vector<agrimot::Boxd> det = {{0, 0, 10, 10}, {0, -10, 10, 20}};
  const agrimot::DetectionCounts d = agrimot::match_detections(gt, det);
  CHECK(d.tp == 1);
  CHECK(d.fp == 1);
  CHECK(d.fn == 1);
}

TEST_CASE("HOTA's similarity sums round as NumPy's", "[eval][hota][ties]") {
  // One row of 16 entries, 1 at 0 and 2^-53 at 1 and 9. NumPy sums a row pairwise: eight partial
  // sums, the second 2^-53 + 2^-53 = 2^-52, so the row sums to 1 + 2^-52; a running sum would
  // round 1 + 2^-53 down to 1 twice. A column is summed down the rows (1 when 16 x 2), except a
  // single column, which is contiguous and summed pairwise again (1 + 2^-52 when 16 x 1).
  // NumPy 1.24 gives these values for .sum(1) and .sum(0).
  const double tiny = std::ldexp(1.0, -53);
  const double up = 1.0 + std::ldexp(1.0, -52);
  std::vector<double> row_sum(16), col_sum(16), scratch(16);
  const std::vector<agrimot::BoxOverlap> row = {{0, 0, 1.0, 0}, {0, 1, tiny, 0}, {0, 9, tiny, 0}};
  agrimot::detail::similarity_sums(row.data(), row.data() + row.size(), 1, 16, row_sum, col_sum,
                                   scratch);
  CHECK(row_sum[0] == up);
  CHECK(col_sum[1] == tiny);

  const std::vector<agrimot::BoxOverlap> column = {
      {0, 0, 1.0, 0}, {1, 0, tiny, 0}, {9, 0, tiny, 0}};
  agrimot::detail::similarity_sums(column.data(), column.data() + column.size(), 16, 2, row_sum,
                                   col_sum, scratch);
  CHECK(col_sum[0] == 1.0);
  CHECK(row_sum[9] == tiny);
  agrimot::detail::similarity_sums(column.data(), column.data() + column.size(), 16, 1, row_sum,
                                   col_sum, scratch);
  CHECK(col_sum[0] == up);
}
