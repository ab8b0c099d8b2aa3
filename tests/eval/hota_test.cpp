// HOTA on sequences small enough to compute by hand (Luiten et al. 2021, with TrackEval's
// conventions: 19 thresholds 0.05 + 0.05 i, IoU >= alpha - eps, max(1, .) guards, LocA 1 when
// there are no true positives).
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "agrimot/eval/hota.hpp"
#include "sequence_builder.hpp"

using agrimot::alpha_mean;
using agrimot::evaluate_hota;
using agrimot::hota_alpha_count;
using agrimot::HotaResult;
using agrimot::test::sequence;

namespace {

void check_all(const agrimot::AlphaArray<double>& values, double expected) {
  for (std::size_t a = 0; a < hota_alpha_count; ++a) {
    INFO("alpha index " << a);
    CHECK(values[a] == Approx(expected).margin(1e-15));
  }
}

}  // namespace

TEST_CASE("HOTA thresholds are np.arange(0.05, 0.99, 0.05)", "[eval][hota]") {
  const auto alpha = agrimot::hota_alphas();
  CHECK(alpha[0] == 0.05);
  CHECK(alpha[1] == 0.1);
  // np.arange forms 0.05 + 11 * 0.05, which rounds to the double above 0.6.
  CHECK(alpha[11] == 0.6000000000000001);
  CHECK(alpha[11] > 0.6);
  CHECK(alpha[18] == Approx(0.95).margin(1e-15));
}

TEST_CASE("alpha_mean sums in NumPy's pairwise order", "[eval][hota]") {
  agrimot::AlphaArray<double> v{};
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = 1.0 / static_cast<double>(i + 3);
  // NumPy for 19 values: eight partial sums over [0,8) + [8,16), combined as a tree, then 16..18.
  double r[8];
  for (int j = 0; j < 8; ++j) r[j] = v[j] + v[8 + j];
  double s = ((r[0] + r[1]) + (r[2] + r[3])) + ((r[4] + r[5]) + (r[6] + r[7]));
  s += v[16];
  s += v[17];
  s += v[18];
  CHECK(alpha_mean(v) == s / 19.0);
}

TEST_CASE("HOTA of perfect tracking is 1 whatever the tracker ids", "[eval][hota]") {
  const auto seq = sequence({{1, 1, 0, 0, 10, 10},
                             {1, 2, 50, 0, 10, 20},
                             {2, 1, 1, 0, 10, 10},
                             {2, 2, 51, 0, 10, 20},
                             {3, 1, 2, 0, 10, 10}},
                            {{1, 7, 0, 0, 10, 10},
                             {1, 9, 50, 0, 10, 20},
                             {2, 7, 1, 0, 10, 10},
                             {2, 9, 51, 0, 10, 20},
                             {3, 7, 2, 0, 10, 10}});
  const HotaResult h = evaluate_hota(seq);
  for (std::size_t a = 0; a < hota_alpha_count; ++a) {
    CHECK(h.tp[a] == 5);
    CHECK(h.fn[a] == 0);
    CHECK(h.fp[a] == 0);
  }
  check_all(h.hota(), 1.0);
  check_all(h.det_a(), 1.0);
  check_all(h.ass_a, 1.0);
  check_all(h.ass_re, 1.0);
  check_all(h.ass_pr, 1.0);
  check_all(h.loc_a, 1.0);
  check_all(h.owta(), 1.0);
}

TEST_CASE("HOTA of an empty tracker is 0 with LocA 1", "[eval][hota]") {
  const auto seq = sequence({{1, 1, 0, 0, 10, 10}, {2, 1, 0, 0, 10, 10}, {4, 3, 0, 0, 5, 5}}, {});
  const HotaResult h = evaluate_hota(seq);
  for (std::size_t a = 0; a < hota_alpha_count; ++a) {
    CHECK(h.tp[a] == 0);
    CHECK(h.fn[a] == 3);
    CHECK(h.fp[a] == 0);
  }
  check_all(h.hota(), 0.0);
  check_all(h.det_a(), 0.0);
  check_all(h.ass_a, 0.0);
  check_all(h.loc_a, 1.0);
}

TEST_CASE("HOTA of a tracker without ground truth counts every box as FP", "[eval][hota]") {
  const auto seq = sequence({}, {{1, 4, 0, 0, 10, 10}, {3, 4, 0, 0, 10, 10}});
  const HotaResult h = evaluate_hota(seq);
  for (std::size_t a = 0; a < hota_alpha_count; ++a) CHECK(h.fp[a] == 2);
  check_all(h.hota(), 0.0);
  check_all(h.det_pr(), 0.0);
  check_all(h.loc_a, 1.0);
}

TEST_CASE("HOTA of one ID switch halves AssA", "[eval][hota]") {
  // One object in frames 1-4, tracked as id 10 in frames 1-2 and as id 20 in frames 3-4, IoU 1.
  // Per threshold: TP 4, DetA 1. Pair (1,10): 2 matches, |gt| 4, |tr| 2 -> A = 2 / (4 + 2 - 2).
  // AssA = (2 * 0.5 + 2 * 0.5) / 4 = 0.5; AssRe = (2 * 2/4 + 2 * 2/4) / 4 = 0.5;
  // AssPr = (2 * 2/2 + 2 * 2/2) / 4 = 1.
  const auto seq = sequence(
      {{1, 1, 0, 0, 10, 10}, {2, 1, 0, 0, 10, 10}, {3, 1, 0, 0, 10, 10}, {4, 1, 0, 0, 10, 10}},
      {{1, 10, 0, 0, 10, 10}, {2, 10, 0, 0, 10, 10}, {3, 20, 0, 0, 10, 10}, {4, 20, 0, 0, 10, 10}});
  const HotaResult h = evaluate_hota(seq);
  check_all(h.det_a(), 1.0);
  check_all(h.ass_a, 0.5);
  check_all(h.ass_re, 0.5);
  check_all(h.ass_pr, 1.0);
  check_all(h.hota(), std::sqrt(0.5));
  CHECK(alpha_mean(h.hota()) == Approx(std::sqrt(0.5)).margin(1e-15));
}

TEST_CASE("HOTA matches by global alignment, not by the frame's best IoU", "[eval][hota]") {
  // Object 1 (box 10x10 at the origin) in frames 1-3. Tracker id 1 covers it exactly in frames
  // 1-2 and with IoU 0.6 in frame 3; tracker id 2 appears only in frame 3, with IoU 0.7.
  // Frame 3 Jaccard shares: 0.6/1.3 and 0.7/1.3, so the alignment of (1,1) is
  // (2 + 6/13) / (3 + 3 - (2 + 6/13)) = 16/23 and that of (1,2) is (7/13) / (3 + 1 - 7/13) = 7/45.
  // Scores 16/23 * 0.6 = 0.417 > 7/45 * 0.7 = 0.109: frame 3 matches id 1, although id 2
  // overlaps more.
  const auto seq = sequence(
      {{1, 1, 0, 0, 10, 10}, {2, 1, 0, 0, 10, 10}, {3, 1, 0, 0, 10, 10}},
      {{1, 1, 0, 0, 10, 10}, {2, 1, 0, 0, 10, 10}, {3, 1, 0, 0, 6, 10}, {3, 2, 0, 0, 7, 10}});
  const HotaResult h = evaluate_hota(seq);
  // IoU 0.6 is a TP up to alpha[11] = 0.6000000000000001 thanks to the eps tolerance.
  for (std::size_t a = 0; a < hota_alpha_count; ++a) {
    INFO("alpha index " << a);
    const bool frame3 = a <= 11;
    CHECK(h.tp[a] == (frame3 ? 3 : 2));
    CHECK(h.fn[a] == (frame3 ? 0 : 1));
    CHECK(h.fp[a] == (frame3 ? 1 : 2));
    CHECK(h.ass_a[a] == Approx(frame3 ? 1.0 : 0.5).margin(1e-15));
    CHECK(h.loc_a[a] == Approx(frame3 ? 2.6 / 3.0 : 1.0).margin(1e-15));
  }
  // Matching frame 3 by IoU alone would have given LocA(0) = 2.7 / 3.
  const double expected = (12 * std::sqrt(0.75) + 7 * std::sqrt(0.2)) / 19;
  CHECK(alpha_mean(h.hota()) == Approx(expected).margin(1e-15));
  CHECK(alpha_mean(h.det_a()) == Approx((12 * 0.75 + 7 * 0.4) / 19).margin(1e-15));
}

TEST_CASE("HOTA of a frame range ignores the frames outside it", "[eval][hota]") {
  // The ID switch sequence restricted to frames 1-2 is perfect tracking.
  const auto seq = sequence({{1, 1, 0, 0, 10, 10}, {2, 1, 0, 0, 10, 10}, {3, 1, 0, 0, 10, 10}},
                            {{1, 10, 0, 0, 10, 10}, {2, 10, 0, 0, 10, 10}, {3, 20, 0, 0, 10, 10}});
  const HotaResult h = evaluate_hota(seq, agrimot::FrameRange::first(2));
  check_all(h.hota(), 1.0);
  CHECK(h.tp[0] == 2);
  const HotaResult whole = evaluate_hota(seq, agrimot::FrameRange::first(100));
  CHECK(whole.tp[0] == 3);
}

TEST_CASE("combine_hota sums counts and weights AssA and LocA by TP", "[eval][hota]") {
  HotaResult a, b;
  for (std::size_t i = 0; i < hota_alpha_count; ++i) {
    a.tp[i] = 3;
    a.fn[i] = 1;
    a.fp[i] = 0;
    a.ass_a[i] = 0.5;
    a.loc_a[i] = 0.9;
    b.tp[i] = 1;
    b.fn[i] = 0;
    b.fp[i] = 4;
    b.ass_a[i] = 1.0;
    b.loc_a[i] = 0.5;
  }
  const HotaResult c = agrimot::combine_hota({a, b});
  // DetA = 4 / (4 + 1 + 4); AssA = (3 * 0.5 + 1 * 1) / 4; LocA = (3 * 0.9 + 0.5) / 4.
  check_all(c.det_a(), 4.0 / 9.0);
  check_all(c.ass_a, 2.5 / 4.0);
  check_all(c.loc_a, 3.2 / 4.0);
  check_all(c.hota(), std::sqrt(4.0 / 9.0 * 2.5 / 4.0));
  check_all(agrimot::combine_hota({}).loc_a, 1.0);
}
