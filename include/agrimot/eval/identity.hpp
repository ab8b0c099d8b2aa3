#pragma once
/// \file
/// The identity metrics (Ristani et al. 2016): IDF1, IDP, IDR and their counts IDTP, IDFP,
/// IDFN, as TrackEval computes them.

#include <Eigen/Core>
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "agrimot/assign/solve_assignment.hpp"
#include "agrimot/eval/frame_range.hpp"
#include "agrimot/eval/mot_sequence.hpp"

namespace agrimot {

/// Identity counts of one sequence, or of several summed; the scores follow from them.
struct IdentityResult {
  std::int64_t idtp = 0;  ///< boxes matched (IoU >= 0.5) within the best one-to-one id mapping
  std::int64_t idfp = 0;  ///< tracker boxes outside it
  std::int64_t idfn = 0;  ///< ground-truth boxes outside it

  /// IDF1 = IDTP / (IDTP + (IDFP + IDFN) / 2).
  double idf1() const {
    return static_cast<double>(idtp) /
           std::max(1.0, static_cast<double>(idtp) + 0.5 * static_cast<double>(idfp) +
                             0.5 * static_cast<double>(idfn));
  }
  /// IDP = IDTP / (IDTP + IDFP).
  double idp() const {
    return static_cast<double>(idtp) / std::max(1.0, static_cast<double>(idtp + idfp));
  }
  /// IDR = IDTP / (IDTP + IDFN).
  double idr() const {
    return static_cast<double>(idtp) / std::max(1.0, static_cast<double>(idtp + idfn));
  }

  IdentityResult& operator+=(const IdentityResult& o) {
    idtp += o.idtp;
    idfp += o.idfp;
    idfn += o.idfn;
    return *this;
  }
};

/// Identity metrics of the frames `range` of `seq`. TrackEval assigns ground-truth ids to
/// tracker ids (or to nothing) at least total cost IDFN + IDFP over an (G+T) x (G+T) matrix. With
/// n(g, k) the frames where g and k overlap at IoU >= 0.5, and M the summed n of the assigned
/// pairs, that cost is |GT boxes| + |tracker boxes| - 2M: so the same optimum is the G x T
/// assignment of largest M, solved here on the ids that overlap at all. IDTP = M.
inline IdentityResult evaluate_identity(const MotSequence& seq, FrameRange range) {
  range = seq.clamp(range);
  std::vector<std::int64_t> together(static_cast<std::size_t>(seq.num_pairs()), 0);
  std::int64_t gt_boxes = 0, tracker_boxes = 0;
  for (std::size_t t = range.begin; t < range.end; ++t) {
    gt_boxes += static_cast<std::int64_t>(seq.gt().count(t));
    tracker_boxes += static_cast<std::int64_t>(seq.tracker().count(t));
    const std::size_t o0 = seq.overlap_offset(t);
    for (std::size_t k = o0; k < o0 + seq.overlap_count(t); ++k) {
      const BoxOverlap& o = seq.overlaps()[k];
      if (o.iou >= 0.5) ++together[static_cast<std::size_t>(o.pair)];
    }
  }

  // Compact numbering of the ids that take part in some pair.
  std::vector<int> row(static_cast<std::size_t>(seq.gt().num_ids()), -1);
  std::vector<int> col(static_cast<std::size_t>(seq.tracker().num_ids()), -1);
  int rows = 0, cols = 0;
  for (int p = 0; p < seq.num_pairs(); ++p) {
    if (together[static_cast<std::size_t>(p)] == 0) continue;
    int& r = row[static_cast<std::size_t>(seq.pair(p).gt)];
    int& c = col[static_cast<std::size_t>(seq.pair(p).tracker)];
    if (r < 0) r = rows++;
    if (c < 0) c = cols++;
  }
  std::int64_t best = 0;
  if (rows > 0) {
    Eigen::MatrixXd cost = Eigen::MatrixXd::Zero(rows, cols);
    for (int p = 0; p < seq.num_pairs(); ++p) {
      const std::int64_t n = together[static_cast<std::size_t>(p)];
      if (n == 0) continue;
      cost(row[static_cast<std::size_t>(seq.pair(p).gt)],
           col[static_cast<std::size_t>(seq.pair(p).tracker)]) = -static_cast<double>(n);
    }
    const Assignment a = solve_assignment(cost);
    for (int i = 0; i < rows; ++i) {
      const int j = a.row_to_col[static_cast<std::size_t>(i)];
      if (j >= 0) best -= static_cast<std::int64_t>(cost(i, j));
    }
  }
  IdentityResult r;
  r.idtp = best;
  r.idfn = gt_boxes - best;
  r.idfp = tracker_boxes - best;
  return r;
}

/// Identity metrics of every frame of `seq`.
inline IdentityResult evaluate_identity(const MotSequence& seq) {
  return evaluate_identity(seq, FrameRange::first(seq.num_frames()));
}

/// Identity metrics of several sequences together: the counts summed, the scores recomputed.
inline IdentityResult combine_identity(const std::vector<IdentityResult>& parts) {
  IdentityResult r;
  for (const IdentityResult& s : parts) r += s;
  return r;
}

}  // namespace agrimot
