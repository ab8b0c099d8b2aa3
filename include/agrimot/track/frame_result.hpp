#pragma once
/// \file
/// What one Tracker::step did: where each detection went, which tracks were born and removed.

#include <cstdint>
#include <vector>

#include "agrimot/track/track_id.hpp"

namespace agrimot {

/// The outcome of one tracker step.
struct FrameResult {
  /// The tracker's frame counter for this step (1 for the first step).
  std::int64_t frame = 0;
  /// Per input detection: the track it updated or started.
  std::vector<TrackId> detection_track;
  /// Tracks started by this step's detections, in increasing id order.
  std::vector<TrackId> births;
  /// Tracks removed by this step (tentative tracks that missed; confirmed ones past max_misses).
  std::vector<TrackId> removals;

  void clear() {
    frame = 0;
    detection_track.clear();
    births.clear();
    removals.clear();
  }
};

}  // namespace agrimot
