#pragma once
/// \file
/// HOTA, Higher Order Tracking Accuracy (Luiten et al. 2021), and its parts DetA, AssA, LocA,
/// DetRe, DetPr, AssRe, AssPr and OWTA, computed as TrackEval computes them.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "agrimot/eval/detail/frame_matcher.hpp"
#include "agrimot/eval/detail/pairwise_sum.hpp"
#include "agrimot/eval/frame_range.hpp"
#include "agrimot/eval/mot_sequence.hpp"

namespace agrimot {

/// Number of localisation thresholds α.
inline constexpr std::size_t hota_alpha_count = 19;

/// One value per localisation threshold α.
template <class T>
using AlphaArray = std::array<T, hota_alpha_count>;

/// The thresholds α = 0.05, 0.10, ..., 0.95, formed in double as 0.05 + 0.05 i, the values of
/// TrackEval's np.arange(0.05, 0.99, 0.05) (so α[11] is 0.6000000000000001, not 0.6).
inline AlphaArray<double> hota_alphas() {
  AlphaArray<double> alpha{};
  for (std::size_t i = 0; i < hota_alpha_count; ++i) {
    alpha[i] = 0.05 + static_cast<double>(i) * 0.05;
  }
  return alpha;
}

/// Mean over the thresholds, summed in NumPy's order: how tables report HOTA, DetA, AssA, ...
inline double alpha_mean(const AlphaArray<double>& values) {
  return detail::pairwise_sum(values.data(), values.size()) / static_cast<double>(values.size());
}

/// HOTA of one sequence, or of several combined. Per threshold α: the detection counts and the
/// association and localisation scores; everything else follows from these.
struct HotaResult {
  AlphaArray<std::int64_t> tp{};  ///< true positives |TP_α|
  AlphaArray<std::int64_t> fn{};  ///< false negatives |FN_α|
  AlphaArray<std::int64_t> fp{};  ///< false positives |FP_α|
  AlphaArray<double> ass_a{};     ///< AssA_α, mean association IoU over the true positives
  AlphaArray<double> ass_re{};    ///< AssRe_α
  AlphaArray<double> ass_pr{};    ///< AssPr_α
  AlphaArray<double> loc_a{};  ///< LocA_α, mean IoU of the true positives (1 when there are none)

  /// DetRe_α = TP / (TP + FN).
  AlphaArray<double> det_re() const {
    return per_alpha([this](std::size_t a) { return ratio(tp[a], tp[a] + fn[a]); });
  }
  /// DetPr_α = TP / (TP + FP).
  AlphaArray<double> det_pr() const {
    return per_alpha([this](std::size_t a) { return ratio(tp[a], tp[a] + fp[a]); });
  }
  /// DetA_α = TP / (TP + FN + FP).
  AlphaArray<double> det_a() const {
    return per_alpha([this](std::size_t a) { return ratio(tp[a], tp[a] + fn[a] + fp[a]); });
  }
  /// HOTA_α = sqrt(DetA_α AssA_α).
  AlphaArray<double> hota() const {
    const AlphaArray<double> det = det_a();
    return per_alpha([&](std::size_t a) { return std::sqrt(det[a] * ass_a[a]); });
  }
  /// OWTA_α = sqrt(DetRe_α AssA_α).
  AlphaArray<double> owta() const {
    const AlphaArray<double> re = det_re();
    return per_alpha([&](std::size_t a) { return std::sqrt(re[a] * ass_a[a]); });
  }

 private:
  static double ratio(std::int64_t num, std::int64_t den) {
    return static_cast<double>(num) / std::max(1.0, static_cast<double>(den));
  }
  template <class F>
  static AlphaArray<double> per_alpha(F f) {
    AlphaArray<double> out{};
    for (std::size_t a = 0; a < hota_alpha_count; ++a) out[a] = f(a);
    return out;
  }
};

namespace detail {

constexpr double hota_eps = std::numeric_limits<double>::epsilon();

/// LocA from the summed IoU of the true positives, with TrackEval's 1e-10 guard (1 when TP = 0).
inline double guarded_loc_a(double iou_sum, double tp) {
  return std::max(1e-10, iou_sum) / std::max(1e-10, tp);
}

/// Per id pair, the summed per-frame Jaccard share of its similarity; per id, its box count.
struct HotaAlignment {
  std::vector<double> gt_count;
  std::vector<double> tracker_count;
  std::vector<double> score;  // global alignment score of each id pair
};

/// The row and column sums of one frame's similarity matrix (overlaps [first, last), ng x nk,
/// zero elsewhere), rounded as NumPy's similarity.sum(1) and .sum(0) round them, so that the
/// alignment scores, and with them the ties of the matching, are TrackEval's to the last bit. A
/// row is contiguous: NumPy sums it pairwise over all nk entries, the zeros in their places. A
/// column is summed down the rows one by one, unless nk = 1 makes it contiguous too. `row` is
/// scratch space for nk values.
inline void similarity_sums(const BoxOverlap* first, const BoxOverlap* last, std::size_t ng,
                            std::size_t nk, std::vector<double>& row_sum,
                            std::vector<double>& col_sum, std::vector<double>& row) {
  std::fill(row_sum.begin(), row_sum.begin() + static_cast<std::ptrdiff_t>(ng), 0.0);
  std::fill(col_sum.begin(), col_sum.begin() + static_cast<std::ptrdiff_t>(nk), 0.0);
  for (const BoxOverlap* o = first; o != last;) {  // overlaps come row by row
    const int i = o->gt;
    std::fill(row.begin(), row.begin() + static_cast<std::ptrdiff_t>(nk), 0.0);
    for (; o != last && o->gt == i; ++o) row[static_cast<std::size_t>(o->tracker)] = o->iou;
    row_sum[static_cast<std::size_t>(i)] = pairwise_sum(row.data(), nk);
  }
  if (nk == 1) {
    col_sum[0] = pairwise_sum(row_sum.data(), ng);  // the rows' sums are the column's entries
    return;
  }
  for (const BoxOverlap* o = first; o != last; ++o) {
    col_sum[static_cast<std::size_t>(o->tracker)] += o->iou;
  }
}

inline HotaAlignment hota_alignment(const MotSequence& seq, FrameRange range) {
  const FrameBoxes& gt = seq.gt();
  const FrameBoxes& tr = seq.tracker();
  HotaAlignment out{std::vector<double>(static_cast<std::size_t>(gt.num_ids()), 0.0),
                    std::vector<double>(static_cast<std::size_t>(tr.num_ids()), 0.0),
                    std::vector<double>(static_cast<std::size_t>(seq.num_pairs()), 0.0)};
  std::vector<double> row_sum(seq.max_gt_per_frame()), col_sum(seq.max_tracker_per_frame());
  std::vector<double> row(seq.max_tracker_per_frame());
  for (std::size_t t = range.begin; t < range.end; ++t) {
    for (std::size_t k = gt.offset(t); k < gt.offset(t) + gt.count(t); ++k) {
      out.gt_count[static_cast<std::size_t>(gt.ids()[k])] += 1;
    }
    for (std::size_t k = tr.offset(t); k < tr.offset(t) + tr.count(t); ++k) {
      out.tracker_count[static_cast<std::size_t>(tr.ids()[k])] += 1;
    }
    const BoxOverlap* first = seq.overlaps().data() + seq.overlap_offset(t);
    const BoxOverlap* last = first + seq.overlap_count(t);
    if (first == last) continue;
    similarity_sums(first, last, gt.count(t), tr.count(t), row_sum, col_sum, row);
    for (const BoxOverlap* o = first; o != last; ++o) {
      const double den = col_sum[static_cast<std::size_t>(o->tracker)] +
                         row_sum[static_cast<std::size_t>(o->gt)] - o->iou;
      if (den > hota_eps) out.score[static_cast<std::size_t>(o->pair)] += o->iou / den;
    }
  }
  for (int p = 0; p < seq.num_pairs(); ++p) {
    double& s = out.score[static_cast<std::size_t>(p)];
    const IdPair& ids = seq.pair(p);
    s = s / (out.gt_count[static_cast<std::size_t>(ids.gt)] +
             out.tracker_count[static_cast<std::size_t>(ids.tracker)] - s);
  }
  return out;
}

}  // namespace detail

/// HOTA of the frames `range` of `seq`. The global alignment score of every id pair is gathered
/// over the whole range first; then each frame is matched once, maximising alignment x IoU, and
/// a matched pair is a true positive at every α with IoU >= α - ε.
inline HotaResult evaluate_hota(const MotSequence& seq, FrameRange range) {
  range = seq.clamp(range);
  const detail::HotaAlignment align = detail::hota_alignment(seq, range);
  AlphaArray<double> threshold = hota_alphas();
  for (double& th : threshold) th -= detail::hota_eps;

  HotaResult r;
  AlphaArray<double> iou_sum{};
  std::vector<std::int32_t> matches(static_cast<std::size_t>(seq.num_pairs()) * hota_alpha_count,
                                    0);
  detail::FrameMatcher matcher;
  matcher.reserve(seq.max_gt_per_frame(), seq.max_tracker_per_frame());
  for (std::size_t t = range.begin; t < range.end; ++t) {
    const auto ng = static_cast<std::int64_t>(seq.gt().count(t));
    const auto nk = static_cast<std::int64_t>(seq.tracker().count(t));
    AlphaArray<std::int64_t> tp{};
    AlphaArray<double> frame_iou{};
    const std::size_t o0 = seq.overlap_offset(t), no = seq.overlap_count(t);
    if (no > 0) {
      matcher.reset(seq.gt().count(t), seq.tracker().count(t));
      for (std::size_t k = o0; k < o0 + no; ++k) {
        const BoxOverlap& o = seq.overlaps()[k];
        matcher.set(o.gt, o.tracker, align.score[static_cast<std::size_t>(o.pair)] * o.iou, k);
      }
      matcher.solve();
      for (Eigen::Index i = 0; i < ng; ++i) {
        const Eigen::Index k = matcher.matched_overlap(i);
        if (k < 0) continue;
        const BoxOverlap& o = seq.overlaps()[static_cast<std::size_t>(k)];
        std::int32_t* m = matches.data() + static_cast<std::size_t>(o.pair) * hota_alpha_count;
        for (std::size_t a = 0; a < hota_alpha_count && o.iou >= threshold[a]; ++a) {
          ++tp[a];
          frame_iou[a] += o.iou;
          ++m[a];
        }
      }
    }
    for (std::size_t a = 0; a < hota_alpha_count; ++a) {
      r.tp[a] += tp[a];
      r.fn[a] += ng - tp[a];
      r.fp[a] += nk - tp[a];
      iou_sum[a] += frame_iou[a];
    }
  }

  AlphaArray<double> ass_a{}, ass_re{}, ass_pr{};
  for (int p = 0; p < seq.num_pairs(); ++p) {
    const IdPair& ids = seq.pair(p);
    const double gc = align.gt_count[static_cast<std::size_t>(ids.gt)];
    const double tc = align.tracker_count[static_cast<std::size_t>(ids.tracker)];
    const std::int32_t* m = matches.data() + static_cast<std::size_t>(p) * hota_alpha_count;
    for (std::size_t a = 0; a < hota_alpha_count; ++a) {
      if (m[a] == 0) continue;
      const double mc = m[a];
      ass_a[a] += mc * (mc / std::max(1.0, gc + tc - mc));
      ass_re[a] += mc * (mc / std::max(1.0, gc));
      ass_pr[a] += mc * (mc / std::max(1.0, tc));
    }
  }
  for (std::size_t a = 0; a < hota_alpha_count; ++a) {
    const auto tp = static_cast<double>(r.tp[a]);
    r.ass_a[a] = ass_a[a] / std::max(1.0, tp);
    r.ass_re[a] = ass_re[a] / std::max(1.0, tp);
    r.ass_pr[a] = ass_pr[a] / std::max(1.0, tp);
    r.loc_a[a] = detail::guarded_loc_a(iou_sum[a], tp);
  }
  return r;
}

/// HOTA of every frame of `seq`.
inline HotaResult evaluate_hota(const MotSequence& seq) {
  return evaluate_hota(seq, FrameRange::first(seq.num_frames()));
}

/// HOTA of several sequences together, as TrackEval combines them: the counts are summed and the
/// association and localisation scores averaged with the true positives as weights (never the
/// per-sequence HOTA values averaged).
inline HotaResult combine_hota(const std::vector<HotaResult>& parts) {
  HotaResult r;
  AlphaArray<double> ass_a{}, ass_re{}, ass_pr{}, loc{};
  for (const HotaResult& s : parts) {
    for (std::size_t a = 0; a < hota_alpha_count; ++a) {
      r.tp[a] += s.tp[a];
      r.fn[a] += s.fn[a];
      r.fp[a] += s.fp[a];
      const auto w = static_cast<double>(s.tp[a]);
      ass_a[a] += s.ass_a[a] * w;
      ass_re[a] += s.ass_re[a] * w;
      ass_pr[a] += s.ass_pr[a] * w;
      loc[a] += s.loc_a[a] * w;
    }
  }
  for (std::size_t a = 0; a < hota_alpha_count; ++a) {
    const auto tp = static_cast<double>(r.tp[a]);
    r.ass_a[a] = ass_a[a] / std::max(1.0, tp);
    r.ass_re[a] = ass_re[a] / std::max(1.0, tp);
    r.ass_pr[a] = ass_pr[a] / std::max(1.0, tp);
    r.loc_a[a] = detail::guarded_loc_a(loc[a], tp);
  }
  return r;
}

}  // namespace agrimot
