#pragma once
/// \file
/// A ground-truth / tracker pair of one sequence, prepared once so that any run of its frames can
/// be evaluated without re-reading or recomputing box overlaps.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

#include "agrimot/core/box.hpp"
#include "agrimot/eval/frame_boxes.hpp"
#include "agrimot/eval/frame_range.hpp"

namespace agrimot {

/// A ground-truth box and a tracker box of the same frame that overlap (IoU > 0).
struct BoxOverlap {
  int gt;       ///< position of the ground-truth box within its frame
  int tracker;  ///< position of the tracker box within its frame
  double iou;   ///< agrimot::iou of the two boxes, in (0, 1]
  int pair;     ///< index of the (gt id, tracker id) pair, see MotSequence::pair()
};

/// A (ground-truth id, tracker id) pair whose boxes overlap in at least one frame.
struct IdPair {
  int gt;
  int tracker;
};

/// Ground truth and tracker output of one sequence with the IoU of every overlapping pair of
/// boxes in each frame. Pairs with IoU 0 are left out: no metric here counts them. Both sides get
/// the same number of frames (the larger of the two).
class MotSequence {
 public:
  MotSequence() : overlap_offsets_(1, 0) {}

  MotSequence(FrameBoxes gt, FrameBoxes tracker)
      : gt_(std::move(gt)), tracker_(std::move(tracker)) {
    const std::size_t n = std::max(gt_.num_frames(), tracker_.num_frames());
    gt_.extend_to(n);
    tracker_.extend_to(n);
    compute_overlaps();
  }

  const FrameBoxes& gt() const { return gt_; }
  const FrameBoxes& tracker() const { return tracker_; }
  std::size_t num_frames() const { return gt_.num_frames(); }

  /// `range` with its end clamped to the sequence.
  FrameRange clamp(FrameRange range) const {
    range.end = std::min(range.end, num_frames());
    range.begin = std::min(range.begin, range.end);
    return range;
  }

  /// All overlaps, frame after frame; within a frame by ground-truth box, then tracker box.
  const std::vector<BoxOverlap>& overlaps() const { return overlaps_; }
  /// Index into overlaps() of the first overlap of 0-based frame t.
  std::size_t overlap_offset(std::size_t t) const { return overlap_offsets_[t]; }
  /// Number of overlaps in 0-based frame t.
  std::size_t overlap_count(std::size_t t) const {
    return overlap_offsets_[t + 1] - overlap_offsets_[t];
  }

  int num_pairs() const { return static_cast<int>(pairs_.size()); }
  const IdPair& pair(int index) const { return pairs_[static_cast<std::size_t>(index)]; }

  /// Most ground-truth boxes in one frame.
  std::size_t max_gt_per_frame() const { return max_gt_; }
  /// Most tracker boxes in one frame.
  std::size_t max_tracker_per_frame() const { return max_tracker_; }

 private:
  void compute_overlaps() {
    const std::size_t n = num_frames();
    overlap_offsets_.assign(n + 1, 0);
    std::unordered_map<std::uint64_t, int> pair_index;
    const auto num_tracker_ids = static_cast<std::uint64_t>(tracker_.num_ids());
    for (std::size_t t = 0; t < n; ++t) {
      const std::size_t g0 = gt_.offset(t), ng = gt_.count(t);
      const std::size_t k0 = tracker_.offset(t), nk = tracker_.count(t);
      max_gt_ = std::max(max_gt_, ng);
      max_tracker_ = std::max(max_tracker_, nk);
      for (std::size_t i = 0; i < ng; ++i) {
        const Boxd& a = gt_.boxes()[g0 + i];
        const int gid = gt_.ids()[g0 + i];
        for (std::size_t j = 0; j < nk; ++j) {
          const double s = iou(a, tracker_.boxes()[k0 + j]);
          if (!(s > 0)) continue;
          const int tid = tracker_.ids()[k0 + j];
          const std::uint64_t key =
              static_cast<std::uint64_t>(gid) * num_tracker_ids + static_cast<std::uint64_t>(tid);
          const auto inserted = pair_index.emplace(key, static_cast<int>(pairs_.size()));
          if (inserted.second) pairs_.push_back({gid, tid});
          overlaps_.push_back(
              {static_cast<int>(i), static_cast<int>(j), s, inserted.first->second});
        }
      }
      overlap_offsets_[t + 1] = overlaps_.size();
    }
  }

  FrameBoxes gt_;
  FrameBoxes tracker_;
  std::vector<BoxOverlap> overlaps_;
  std::vector<std::size_t> overlap_offsets_;  // num_frames + 1 entries
  std::vector<IdPair> pairs_;
  std::size_t max_gt_ = 0;
  std::size_t max_tracker_ = 0;
};

}  // namespace agrimot
