#pragma once
/// \file
/// The complete state of a Tracker as a plain value: what a tracker restored from it needs to go
/// on exactly as the tracker it was taken from (docs/tracking.md, "Saving and restoring the world
/// model"). agrimot/io/tracker_state_json.hpp writes it to a file and reads it back.

#include <cstdint>
#include <vector>

#include "agrimot/core/box.hpp"
#include "agrimot/core/gaussian.hpp"
#include "agrimot/track/track.hpp"
#include "agrimot/track/track_id.hpp"
#include "agrimot/track/tracker_config.hpp"

namespace agrimot {

/// Everything a Tracker<Model> keeps from frame to frame, from Tracker::state(); a tracker built
/// from it (Tracker(const TrackerState&)) gives, on every later frame, the very results and
/// tracks, to the last bit, that the original gives. The spatial index and the per-frame scratch
/// are not part of it: they follow from the tracks.
template <class Model>
struct TrackerState {
  /// The scalar of the motion model.
  using Scalar = typename Model::ScalarType;

  /// One live track, as of the tracker's frame: the filter state is predicted to `frame`.
  struct TrackRecord {
    /// Its id (positive; the records are in increasing id order).
    TrackId id = 0;
    /// The filter state (position first), predicted to the tracker's frame.
    Gaussian<Scalar, Model::state_dim> state;
    /// Class, image box and score of the last associated detection.
    int label = 0;
    /// Image box of the last associated detection.
    Box<Scalar> box;
    /// Score of the last associated detection.
    Scalar score = 0;
    /// The tracker's frame counter at birth.
    std::int64_t birth_frame = 0;
    /// The tracker's frame counter at the last association (birth included).
    std::int64_t last_frame = 0;
    /// Frames with an associated detection, birth included.
    int hits = 0;
    /// Length of the run of associations on consecutive frames that ends at last_frame.
    int run = 0;
    /// Lifecycle stage.
    TrackStatus status = TrackStatus::tentative;
  };

  /// The configuration.
  TrackerConfig config;
  /// The motion model with its noise parameters.
  Model model;
  /// Frames processed (0: none yet; there are then no tracks).
  std::int64_t frame = 0;
  /// Stamp of the last frame (meaningless while frame is 0).
  Scalar last_stamp = 0;
  /// The id the next track will get: greater than every id of `tracks`.
  TrackId next_id = 1;
  /// The live tracks, tentative and confirmed, in increasing id order.
  std::vector<TrackRecord> tracks;
};

}  // namespace agrimot
