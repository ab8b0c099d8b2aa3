#pragma once
/// \file
/// agrimot.Tracker's numpy side: a frame's detections from arrays, and what a step did and the
/// world model as struct-of-arrays objects (agrimot.FrameResult, agrimot.TrackArrays), with no
/// Python object per detection or track.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <cstdint>
#include <vector>
#include "agrimot/track/detection.hpp"
#include "agrimot/track/frame_result.hpp"
#include "agrimot/track/tracker.hpp"

namespace agrimot_python {

/// Most detections one step takes: 2^24, far above any camera frame (the library's stress test
/// has 20,000), and below the C++ tracker's int-indexed columns. A larger N is rejected before
/// anything of that size is read or allocated.
inline constexpr pybind11::ssize_t max_detections_per_step = pybind11::ssize_t{1} << 24;

/// The detections of one frame from numpy arrays: means (N, 3), covs (N, 3, 3), and optionally
/// boxes (N, 4) as x, y, w, h, labels (N,) of whole numbers and scores (N,); None gives the
/// defaults of agrimot::Detection (a zero box, label 0, score 1). A size-0 1-D array (an empty
/// list) stands for no detections. Raises agrimot.InvalidArgument for a shape that does not fit,
/// an N above max_detections_per_step, a label that is not a whole number in the range of int,
/// a non-finite box or score; TypeError for a dtype that is not real. The means and covariances
/// are checked by the tracker itself (finite, symmetric, positive definite).
std::vector<agrimot::Detection3d> detections_from_arrays(pybind11::handle means,
                                                         pybind11::handle covs,
                                                         pybind11::handle boxes,
                                                         pybind11::handle labels,
                                                         pybind11::handle scores);

/// agrimot.FrameResult: what one step did, as arrays.
struct FrameArrays {
  std::int64_t frame = 0;
  pybind11::array detection_track_ids;
  pybind11::array matched;
  pybind11::array confirmed;
  pybind11::array births;
  pybind11::array removals;
};

/// `result` as arrays; `confirmed[j]` says whether detection j's track is confirmed after the step.
FrameArrays frame_arrays(const agrimot::FrameResult& result,
                         const std::vector<std::uint8_t>& confirmed);

/// agrimot.TrackArrays: the world model as one array per field, one row per track.
struct TrackArrays {
  std::int64_t frame = 0;
  pybind11::array ids;
  pybind11::array status;
  pybind11::array means;
  pybind11::array covs;
  pybind11::array labels;
  pybind11::array boxes;
  pybind11::array scores;
  pybind11::array hits;
  pybind11::array consecutive_hits;
  pybind11::array misses;
  pybind11::array age;
  pybind11::array last_frame;
};

/// The tracks of `tracker` (all live ones, or the confirmed ones only) as arrays, in id order.
TrackArrays track_arrays(const agrimot::Tracker3d& tracker, bool confirmed_only);

/// Binds agrimot.FrameResult and agrimot.TrackArrays into `m`.
void bind_tracker_arrays(pybind11::module_& m);

}  // namespace agrimot_python
