#pragma once
/// \file
/// The CLEAR-MOT metrics (Bernardin & Stiefelhagen 2008): MOTA, MOTP, MODA, ID switches,
/// mostly tracked / partially tracked / mostly lost and fragmentations, as TrackEval computes them.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "agrimot/eval/detail/frame_matcher.hpp"
#include "agrimot/eval/frame_range.hpp"
#include "agrimot/eval/mot_sequence.hpp"

namespace agrimot {

/// CLEAR-MOT counts of one sequence, or of several summed; the scores follow from them.
struct ClearResult {
  std::int64_t tp = 0;    ///< matched ground-truth boxes
  std::int64_t fn = 0;    ///< unmatched ground-truth boxes
  std::int64_t fp = 0;    ///< unmatched tracker boxes
  std::int64_t idsw = 0;  ///< matches whose tracker id differs from the object's previous one
  std::int64_t mt = 0;    ///< objects matched in more than 80 % of their frames
  std::int64_t pt = 0;    ///< objects matched in 20 % ... 80 % of their frames
  std::int64_t ml = 0;    ///< objects matched in less than 20 % of their frames
  std::int64_t frag = 0;  ///< times a matched trajectory resumed after an interruption
  double iou_sum = 0;     ///< summed IoU of the matches (MOTP's numerator)

  /// MOTA = 1 - (FN + FP + IDSW) / |GT|, as (TP - FP - IDSW) / (TP + FN).
  double mota() const { return static_cast<double>(tp - fp - idsw) / gt_boxes(); }
  /// MODA = (TP - FP) / (TP + FN).
  double moda() const { return static_cast<double>(tp - fp) / gt_boxes(); }
  /// MOTP = mean IoU of the matches.
  double motp() const { return iou_sum / std::max(1.0, static_cast<double>(tp)); }

  ClearResult& operator+=(const ClearResult& o) {
    tp += o.tp;
    fn += o.fn;
    fp += o.fp;
    idsw += o.idsw;
    mt += o.mt;
    pt += o.pt;
    ml += o.ml;
    frag += o.frag;
    iou_sum += o.iou_sum;
    return *this;
  }

 private:
  double gt_boxes() const { return std::max(1.0, static_cast<double>(tp + fn)); }
};

/// CLEAR-MOT of the frames `range` of `seq`. Each frame is matched once at IoU >= 0.5 - ε,
/// maximising 1000 x (the pair continues a match of the previous frame) + IoU, so that ongoing
/// matches are kept first and the summed IoU is largest second.
inline ClearResult evaluate_clear(const MotSequence& seq, FrameRange range) {
  constexpr double eps = std::numeric_limits<double>::epsilon();
  constexpr double threshold = 0.5 - eps;
  range = seq.clamp(range);
  const FrameBoxes& gt = seq.gt();
  const FrameBoxes& tr = seq.tracker();
  const auto num_ids = static_cast<std::size_t>(gt.num_ids());
  std::vector<std::int64_t> frames(num_ids, 0), matched(num_ids, 0), runs(num_ids, 0);
  std::vector<int> last_tracker(num_ids, -1);  // tracker id of the latest match, any frame before
  std::vector<int> prev_tracker(num_ids, -1);  // tracker id matched in the previous matched frame
  std::vector<std::int64_t> prev_step(num_ids, -1);  // when prev_tracker was set
  std::int64_t step = 0;  // frames that had boxes on both sides: TrackEval's "previous timestep"

  ClearResult r;
  detail::FrameMatcher matcher;
  matcher.reserve(seq.max_gt_per_frame(), seq.max_tracker_per_frame());
  for (std::size_t t = range.begin; t < range.end; ++t) {
    const std::size_t g0 = gt.offset(t), ng = gt.count(t);
    const std::size_t k0 = tr.offset(t), nk = tr.count(t);
    if (ng == 0) {
      r.fp += static_cast<std::int64_t>(nk);
      continue;
    }
    for (std::size_t i = 0; i < ng; ++i) ++frames[static_cast<std::size_t>(gt.ids()[g0 + i])];
    if (nk == 0) {
      r.fn += static_cast<std::int64_t>(ng);
      continue;
    }
    ++step;
    const auto continues = [&](std::size_t gid, int tid) {
      return prev_step[gid] == step - 1 && prev_tracker[gid] == tid;
    };
    std::int64_t num_matches = 0;
    double frame_iou = 0;
    const std::size_t o0 = seq.overlap_offset(t), no = seq.overlap_count(t);
    if (no > 0) {
      matcher.reset(ng, nk);
      for (std::size_t k = o0; k < o0 + no; ++k) {
        const BoxOverlap& o = seq.overlaps()[k];
        if (o.iou < threshold) continue;
        const auto gid = static_cast<std::size_t>(gt.ids()[g0 + static_cast<std::size_t>(o.gt)]);
        const int tid = tr.ids()[k0 + static_cast<std::size_t>(o.tracker)];
        matcher.set(o.gt, o.tracker, (continues(gid, tid) ? 1000.0 : 0.0) + o.iou, k);
      }
      matcher.solve();
      for (std::size_t i = 0; i < ng; ++i) {
        const Eigen::Index k = matcher.matched_overlap(static_cast<Eigen::Index>(i));
        if (k < 0) continue;
        const BoxOverlap& o = seq.overlaps()[static_cast<std::size_t>(k)];
        if (!(matcher.score(o.gt, o.tracker) > eps)) continue;
        const auto gid = static_cast<std::size_t>(gt.ids()[g0 + i]);
        const int tid = tr.ids()[k0 + static_cast<std::size_t>(o.tracker)];
        if (last_tracker[gid] >= 0 && last_tracker[gid] != tid) ++r.idsw;
        if (prev_step[gid] != step - 1) ++runs[gid];
        last_tracker[gid] = tid;
        prev_tracker[gid] = tid;
        prev_step[gid] = step;
        ++matched[gid];
        ++num_matches;
        frame_iou += o.iou;
      }
    }
    r.tp += num_matches;
    r.fn += static_cast<std::int64_t>(ng) - num_matches;
    r.fp += static_cast<std::int64_t>(nk) - num_matches;
    r.iou_sum += frame_iou;
  }

  for (std::size_t g = 0; g < num_ids; ++g) {
    if (frames[g] == 0) continue;
    const double ratio = static_cast<double>(matched[g]) / static_cast<double>(frames[g]);
    if (ratio > 0.8) {
      ++r.mt;
    } else if (ratio >= 0.2) {
      ++r.pt;
    } else {
      ++r.ml;
    }
    if (runs[g] > 0) r.frag += runs[g] - 1;
  }
  return r;
}

/// CLEAR-MOT of every frame of `seq`.
inline ClearResult evaluate_clear(const MotSequence& seq) {
  return evaluate_clear(seq, FrameRange::first(seq.num_frames()));
}

/// CLEAR-MOT of several sequences together: every count summed, the scores recomputed.
inline ClearResult combine_clear(const std::vector<ClearResult>& parts) {
  ClearResult r;
  for (const ClearResult& s : parts) r += s;
  return r;
}

}  // namespace agrimot
