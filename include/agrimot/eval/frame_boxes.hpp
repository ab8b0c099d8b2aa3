#pragma once
/// \file
/// The boxes of one side of a tracking sequence (ground truth or tracker), grouped by frame.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "agrimot/core/box.hpp"
#include "agrimot/core/error.hpp"

namespace agrimot {

/// One object's box in one frame: a row of a MOTChallenge file.
struct TrackedBox {
  std::size_t frame = 1;  ///< 1-based frame number
  std::int64_t id = 0;    ///< object (ground truth) or track (tracker) id
  Boxd box;
};

/// All boxes of one side of a sequence, stored frame by frame in flat arrays (no allocation per
/// frame). Ids are renumbered 0 ... num_ids() - 1 in increasing order of the original ids, as
/// TrackEval does; within a frame the boxes keep their input order.
class FrameBoxes {
 public:
  /// The largest frame number a sequence may have: 2^24 frames, over six days at 30 Hz. The
  /// frames are stored as an array of offsets, one per frame number (8 bytes each, 128 MiB at
  /// the limit), so that a file naming a huge frame cannot make it allocate gigabytes.
  static constexpr std::size_t max_frames = std::size_t{1} << 24;

  FrameBoxes() : offsets_(1, 0) {}

  /// Groups `boxes` by frame. The sequence has max(num_frames, last frame in `boxes`) frames.
  /// Throws InvalidArgument for frame 0, a frame (or num_frames) above max_frames, a non-finite
  /// box, a negative width or height, or an id that appears twice in one frame.
  explicit FrameBoxes(const std::vector<TrackedBox>& boxes, std::size_t num_frames = 0) {
    if (num_frames > max_frames) throw InvalidArgument(frame_limit_message(num_frames));
    for (const TrackedBox& b : boxes) {
      if (b.frame == 0) throw InvalidArgument("FrameBoxes: frames are numbered from 1");
      if (b.frame > max_frames) throw InvalidArgument(frame_limit_message(b.frame));
      if (!(std::isfinite(b.box.x) && std::isfinite(b.box.y) && std::isfinite(b.box.w) &&
            std::isfinite(b.box.h))) {
        throw InvalidArgument("FrameBoxes: non-finite box in frame " + std::to_string(b.frame));
      }
      if (b.box.w < 0 || b.box.h < 0) {
        throw InvalidArgument("FrameBoxes: negative box size in frame " + std::to_string(b.frame));
      }
      num_frames = std::max(num_frames, b.frame);
    }
    number_ids(boxes);
    group_by_frame(boxes, num_frames);
  }

  std::size_t num_frames() const { return offsets_.size() - 1; }
  std::size_t num_boxes() const { return boxes_.size(); }
  int num_ids() const { return static_cast<int>(original_ids_.size()); }

  /// Index into ids() / boxes() of the first box of 0-based frame t.
  std::size_t offset(std::size_t t) const { return offsets_[t]; }
  /// Number of boxes in 0-based frame t.
  std::size_t count(std::size_t t) const { return offsets_[t + 1] - offsets_[t]; }

  /// Renumbered id of every box, frame after frame.
  const std::vector<int>& ids() const { return ids_; }
  /// Every box, frame after frame.
  const std::vector<Boxd>& boxes() const { return boxes_; }
  /// The id as given, of renumbered id `index`.
  std::int64_t original_id(int index) const {
    return original_ids_[static_cast<std::size_t>(index)];
  }

  /// Appends empty frames until the sequence has num_frames frames (at most max_frames).
  void extend_to(std::size_t num_frames) {
    if (num_frames > max_frames) throw InvalidArgument(frame_limit_message(num_frames));
    if (num_frames > this->num_frames()) offsets_.resize(num_frames + 1, boxes_.size());
  }

 private:
  void number_ids(const std::vector<TrackedBox>& boxes) {
    original_ids_.reserve(boxes.size());
    for (const TrackedBox& b : boxes) original_ids_.push_back(b.id);
    std::sort(original_ids_.begin(), original_ids_.end());
    original_ids_.erase(std::unique(original_ids_.begin(), original_ids_.end()),
                        original_ids_.end());
  }

  int index_of(std::int64_t id) const {
    const auto it = std::lower_bound(original_ids_.begin(), original_ids_.end(), id);
    return static_cast<int>(it - original_ids_.begin());
  }

  // Counting sort by frame, stable, so each frame keeps the input order of its boxes.
  static std::string frame_limit_message(std::size_t frame) {
    return "FrameBoxes: frame " + std::to_string(frame) + " is above the limit of " +
           std::to_string(max_frames) + " frames";
  }

  void group_by_frame(const std::vector<TrackedBox>& boxes, std::size_t num_frames) {
    offsets_.assign(num_frames + 1, 0);
    for (const TrackedBox& b : boxes) ++offsets_[b.frame];
    for (std::size_t t = 0; t < num_frames; ++t) offsets_[t + 1] += offsets_[t];
    std::vector<std::size_t> next(offsets_.begin(), offsets_.end() - 1);
    ids_.resize(boxes.size());
    boxes_.resize(boxes.size());
    for (const TrackedBox& b : boxes) {
      const std::size_t k = next[b.frame - 1]++;
      ids_[k] = index_of(b.id);
      boxes_[k] = b.box;
    }
    std::vector<std::size_t> last_frame(original_ids_.size(), 0);
    for (std::size_t t = 0; t < num_frames; ++t) {
      for (std::size_t k = offsets_[t]; k < offsets_[t + 1]; ++k) {
        std::size_t& seen = last_frame[static_cast<std::size_t>(ids_[k])];
        if (seen == t + 1) {
          throw InvalidArgument("FrameBoxes: id " + std::to_string(original_id(ids_[k])) +
                                " appears twice in frame " + std::to_string(t + 1));
        }
        seen = t + 1;
      }
    }
  }

  std::vector<std::size_t> offsets_;  // num_frames + 1 entries
  std::vector<int> ids_;
  std::vector<Boxd> boxes_;
  std::vector<std::int64_t> original_ids_;  // sorted, unique
};

}  // namespace agrimot
