// HOTA / CLEAR-MOT / IDF1 on two real MOT15 sequences (tests/data/mot-real: MOTChallenge ground
// truth and the CEM tracker's output), against TrackEval (MOT15, no preprocessing). The
// TUD-Campus values are those published with the task to 9 digits; the others were produced by
// TrackEval's metric code on the same files.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "agrimot/eval/mot_metrics.hpp"
#include "agrimot/io/mot_txt.hpp"

using agrimot::alpha_mean;
using agrimot::hota_alpha_count;
using agrimot::MotResult;

namespace {

MotResult evaluate(const std::string& seq) {
  const std::string dir = std::string(AGRIMOT_TEST_DATA_DIR) + "/mot-real/" + seq + "/";
  return agrimot::evaluate_mot(agrimot::io::read_mot_sequence(dir + "gt.txt", dir + "tracker.txt"));
}

}  // namespace

TEST_CASE("TUD-Campus agrees with TrackEval to the published 9 digits", "[eval][mot-real]") {
  const MotResult r = evaluate("TUD-Campus");
  const auto nine = [](double v) { return Approx(v).margin(5e-10); };
  CHECK(alpha_mean(r.hota.hota()) == nine(0.391397438));
  CHECK(alpha_mean(r.hota.det_a()) == nine(0.418047030));
  CHECK(alpha_mean(r.hota.ass_a) == nine(0.369120681));
  CHECK(alpha_mean(r.hota.loc_a) == nine(0.770052227));
  CHECK(r.clear.mota() == nine(0.526462396));
  CHECK(r.clear.motp() == nine(0.722798915));
  CHECK(r.identity.idf1() == nine(0.557659208));
  CHECK(r.clear.idsw == 7);
}

TEST_CASE("TUD-Campus and TUD-Stadtmitte agree with TrackEval on every metric",
          "[eval][mot-real]") {
  const auto close = [](double v) { return Approx(v).margin(1e-12); };
  const MotResult c = evaluate("TUD-Campus");
  CHECK(alpha_mean(c.hota.det_re()) == close(0.4415774813077262));
  CHECK(alpha_mean(c.hota.det_pr()) == close(0.7140825035561879));
  CHECK(alpha_mean(c.hota.ass_re) == close(0.38322491394349667));
  CHECK(alpha_mean(c.hota.ass_pr) == close(0.754049776587294));
  CHECK(c.hota.hota()[0] == close(0.549351167667314));
  CHECK(c.hota.loc_a[0] == close(0.7028031039882366));
  CHECK(alpha_mean(c.hota.owta()) == close(0.4033946608922166));
  CHECK(c.clear.moda() == close(0.5459610027855153));
  CHECK(c.clear.tp == 209);
  CHECK(c.clear.fp == 13);
  CHECK(c.clear.fn == 150);
  CHECK(c.clear.mt == 1);
  CHECK(c.clear.pt == 6);
  CHECK(c.clear.ml == 1);
  CHECK(c.clear.frag == 7);
  CHECK(c.identity.idtp == 162);
  CHECK(c.identity.idfp == 60);
  CHECK(c.identity.idfn == 197);

  const MotResult s = evaluate("TUD-Stadtmitte");
  CHECK(alpha_mean(s.hota.hota()) == close(0.3978490169927877));
  CHECK(alpha_mean(s.hota.det_a()) == close(0.3922675723693166));
  CHECK(alpha_mean(s.hota.ass_a) == close(0.4088407518112996));
  CHECK(alpha_mean(s.hota.loc_a) == close(0.737521177178062));
  CHECK(alpha_mean(s.hota.owta()) == close(0.40971145901913486));
  CHECK(s.clear.mota() == close(0.5640138408304498));
  CHECK(s.clear.motp() == close(0.6540957044559912));
  CHECK(s.identity.idf1() == close(0.6446194225721785));
  CHECK(s.clear.tp == 704);
  CHECK(s.clear.fp == 45);
  CHECK(s.clear.fn == 452);
  CHECK(s.clear.idsw == 7);
  CHECK(s.clear.mt == 5);
  CHECK(s.clear.pt == 4);
  CHECK(s.clear.ml == 1);
  CHECK(s.clear.frag == 6);
  CHECK(s.identity.idtp == 614);
  CHECK(s.identity.idfp == 135);
  CHECK(s.identity.idfn == 542);
}

TEST_CASE("TUD-Campus + TUD-Stadtmitte combine by summing counts", "[eval][mot-real]") {
  const MotResult c = evaluate("TUD-Campus");
  const MotResult s = evaluate("TUD-Stadtmitte");
  const MotResult both = agrimot::combine_mot({c, s});

  // CLEAR and identity from the integer counts checked above.
  CHECK(both.clear.mota() ==
        Approx((209.0 + 704 - 13 - 45 - 7 - 7) / (209 + 704 + 150 + 452)).margin(1e-15));
  CHECK(both.clear.idsw == 14);
  CHECK(both.identity.idf1() ==
        Approx(776.0 / (776 + 0.5 * (60 + 135) + 0.5 * (197 + 542))).margin(1e-15));

  // HOTA per threshold: summed TP / FN / FP, AssA weighted by TP; then the mean over alpha.
  double hota_sum = 0;
  for (std::size_t a = 0; a < hota_alpha_count; ++a) {
    const double tp = double(c.hota.tp[a] + s.hota.tp[a]);
    const double fn = double(c.hota.fn[a] + s.hota.fn[a]);
    const double fp = double(c.hota.fp[a] + s.hota.fp[a]);
    const double det_a = tp / (tp + fn + fp);
    // At the highest thresholds neither sequence has a TP: AssA is 0 / max(1, 0) = 0.
    const double ass_a =
        (c.hota.ass_a[a] * double(c.hota.tp[a]) + s.hota.ass_a[a] * double(s.hota.tp[a])) /
        std::max(1.0, tp);
    CHECK(both.hota.det_a()[a] == Approx(det_a).margin(1e-15));
    CHECK(both.hota.ass_a[a] == Approx(ass_a).margin(1e-15));
    hota_sum += std::sqrt(det_a * ass_a);
  }
  CHECK(alpha_mean(both.hota.hota()) == Approx(hota_sum / 19).margin(1e-14));
  // ... which is TrackEval's combined value, and not the mean of the two sequences' HOTA.
  CHECK(alpha_mean(both.hota.hota()) == Approx(0.3999570912884786).margin(1e-12));
  CHECK(alpha_mean(both.hota.loc_a) == Approx(0.7324802580659768).margin(1e-12));
  CHECK(both.clear.motp() == Approx(0.6698229455064297).margin(1e-12));
}
