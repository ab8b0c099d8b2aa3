// agrimot.Tracker's arrays: detections in, what a step did and the world model out.
#include "tracker_arrays.hpp"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>
#include "agrimot/core/error.hpp"
#include "agrimot/track/track.hpp"
#include "arrays.hpp"

namespace py = pybind11;

namespace agrimot_python {
namespace {

using Int64Array = py::array_t<std::int64_t, py::array::c_style>;
using BoolArray = py::array_t<bool, py::array::c_style>;

/// `obj` as an array of a real dtype, not yet converted, for its shape to be checked before it
/// is: TypeError for None, strings, complex, ... whatever their shape.
py::array real_array(py::handle obj, const char* name) {
  py::array a = as_array(obj, name);
  require_real_dtype(a, name);
  return a;
}

/// `a` (of a real dtype) as a C-contiguous float64 array; MemoryError, before trying, for a copy
/// beyond the machine's memory.
Float64Array converted(const py::array& a, const char* name) {
  require_allocatable(a.size(), sizeof(double), name);
  return as_float64(a, name);
}

/// Whether `a` is a size-0 1-D array, as np.asarray([]) is: read as no detections.
bool empty_list(const py::array& a) { return a.ndim() == 1 && a.shape(0) == 0; }

/// An optional per-detection array of shape (n, ...) as float64, finite; empty when None.
Float64Array optional_float64(py::handle obj, const char* name, py::ssize_t n,
                              std::initializer_list<py::ssize_t> shape) {
  if (obj.is_none()) return Float64Array();
  const py::array a = real_array(obj, name);
  if (!(n == 0 && empty_list(a))) require_shape(a, name, shape);
  Float64Array values = converted(a, name);
  require_finite(values, name);
  return values;
}

/// The labels: any real dtype, each a whole number in the range of int (float dtypes included,
/// as detectors often give classes as floats).
std::vector<int> labels_from(py::handle obj, py::ssize_t n) {
  std::vector<int> labels;
  if (obj.is_none()) return labels;
  const py::array a = real_array(obj, "labels");
  if (!(n == 0 && empty_list(a))) require_shape(a, "labels", {n});
  // Exact for every int: a value beyond the range of int stays beyond it when rounded to double.
  const Float64Array values = converted(a, "labels");
  labels.resize(static_cast<std::size_t>(n));
  const double* p = values.data();
  for (py::ssize_t j = 0; j < n; ++j) {
    const double v = p[j];
    if (!(std::isfinite(v) && std::floor(v) == v && v >= std::numeric_limits<int>::min() &&
          v <= std::numeric_limits<int>::max())) {
      throw agrimot::InvalidArgument("labels[" + std::to_string(j) +
                                     "] is not a whole number in the range of a C++ int (" +
                                     std::to_string(v) + ")");
    }
    labels[static_cast<std::size_t>(j)] = static_cast<int>(v);
  }
  return labels;
}

/// A new int64 array holding `values`.
template <class Values>
Int64Array int64_array(const Values& values) {
  Int64Array out(static_cast<py::ssize_t>(values.size()));
  std::int64_t* p = out.mutable_data();
  for (std::size_t i = 0; i < values.size(); ++i) p[i] = static_cast<std::int64_t>(values[i]);
  return out;
}

}  // namespace

std::vector<agrimot::Detection3d> detections_from_arrays(py::handle means, py::handle covs,
                                                         py::handle boxes, py::handle labels,
                                                         py::handle scores) {
  const py::array means_in = real_array(means, "means");
  const py::array covs_in = real_array(covs, "covs");
  py::ssize_t n = 0;
  if (!empty_list(means_in)) {
    require_shape(means_in, "means", {-1, 3});
    n = means_in.shape(0);
    if (n > max_detections_per_step) {
      throw agrimot::InvalidArgument("means holds " + std::to_string(n) +
                                     " detections, more than the " +
                                     std::to_string(max_detections_per_step) +
                                     " one step takes (Tracker.MAX_DETECTIONS_PER_STEP)");
    }
  }
  if (!(n == 0 && empty_list(covs_in))) require_shape(covs_in, "covs", {n, 3, 3});
  const Float64Array m = converted(means_in, "means");
  const Float64Array c = converted(covs_in, "covs");
  const Float64Array b = optional_float64(boxes, "boxes", n, {n, 4});
  const Float64Array s = optional_float64(scores, "scores", n, {n});
  const std::vector<int> l = labels_from(labels, n);

  require_allocatable(n, sizeof(agrimot::Detection3d), "means");
  std::vector<agrimot::Detection3d> detections(static_cast<std::size_t>(n));
  for (py::ssize_t j = 0; j < n; ++j) {
    agrimot::Detection3d& d = detections[static_cast<std::size_t>(j)];
    const double* mean = m.data() + 3 * j;
    const double* cov = c.data() + 9 * j;
    for (int r = 0; r < 3; ++r) {
      d.position.mean(r) = mean[r];
      for (int k = 0; k < 3; ++k) d.position.cov(r, k) = cov[3 * r + k];
    }
    if (b.size() > 0) {
      const double* box = b.data() + 4 * j;
      d.box = {box[0], box[1], box[2], box[3]};
    }
    if (!l.empty()) d.label = l[static_cast<std::size_t>(j)];
    if (s.size() > 0) d.score = s.data()[j];
  }
  return detections;
}

FrameArrays frame_arrays(const agrimot::FrameResult& result,
                         const std::vector<std::uint8_t>& confirmed) {
  FrameArrays out;
  out.frame = result.frame;
  const auto n = static_cast<py::ssize_t>(result.detection_track.size());
  out.detection_track_ids = int64_array(result.detection_track);
  // Ids increase in order of birth: the tracks born this frame have the highest ids.
  const agrimot::TrackId first_birth =
      result.births.empty() ? std::numeric_limits<agrimot::TrackId>::max() : result.births.front();
  BoolArray matched(n);
  BoolArray is_confirmed(n);
  for (py::ssize_t j = 0; j < n; ++j) {
    matched.mutable_data()[j] = result.detection_track[static_cast<std::size_t>(j)] < first_birth;
    is_confirmed.mutable_data()[j] = confirmed[static_cast<std::size_t>(j)] != 0;
  }
  out.matched = matched;
  out.confirmed = is_confirmed;
  out.births = int64_array(result.births);
  out.removals = int64_array(result.removals);
  return out;
}

TrackArrays track_arrays(const agrimot::Tracker3d& tracker, bool confirmed_only) {
  const auto& tracks = tracker.tracks();
  const auto m =
      static_cast<py::ssize_t>(confirmed_only ? tracker.confirmed_count() : tracks.size());
  TrackArrays out;
  out.frame = tracker.frame();
  Int64Array ids(m);
  py::array_t<std::uint8_t> status(m);
  Float64Array means({m, py::ssize_t{3}});
  Float64Array covs({m, py::ssize_t{3}, py::ssize_t{3}});
  Int64Array labels(m);
  Float64Array boxes({m, py::ssize_t{4}});
  Float64Array scores(m);
  Int64Array hits(m);
  Int64Array consecutive_hits(m);
  Int64Array misses(m);
  Int64Array age(m);
  Int64Array last_frame(m);
  py::ssize_t i = 0;
  for (const auto& t : tracks) {
    if (confirmed_only && !t.confirmed()) continue;
    ids.mutable_data()[i] = static_cast<std::int64_t>(t.id());
    status.mutable_data()[i] = t.confirmed() ? 1 : 0;
    const auto position = t.position();
    double* mean = means.mutable_data() + 3 * i;
    double* cov = covs.mutable_data() + 9 * i;
    for (int r = 0; r < 3; ++r) {
      mean[r] = position.mean(r);
      for (int k = 0; k < 3; ++k) cov[3 * r + k] = position.cov(r, k);
    }
    labels.mutable_data()[i] = t.label();
    const auto& box = t.box();
    double* row = boxes.mutable_data() + 4 * i;
    row[0] = box.x;
    row[1] = box.y;
    row[2] = box.w;
    row[3] = box.h;
    scores.mutable_data()[i] = t.score();
    hits.mutable_data()[i] = t.hits();
    consecutive_hits.mutable_data()[i] = t.consecutive_hits();
    misses.mutable_data()[i] = t.misses();
    age.mutable_data()[i] = t.age();
    last_frame.mutable_data()[i] = t.last_frame();
    ++i;
  }
  out.ids = ids;
  out.status = status;
  out.means = means;
  out.covs = covs;
  out.labels = labels;
  out.boxes = boxes;
  out.scores = scores;
  out.hits = hits;
  out.consecutive_hits = consecutive_hits;
  out.misses = misses;
  out.age = age;
  out.last_frame = last_frame;
  return out;
}

void bind_tracker_arrays(py::module_& m) {
  py::class_<FrameArrays> frame(m, "FrameResult", R"doc(What one Tracker.step did, as numpy arrays.

N is the number of detections given to the step.

Attributes
----------
frame : int
    The tracker's frame counter for this step (1 for the first step).
detection_track_ids : numpy.ndarray of int64, shape (N,)
    For each detection, the id of the track it updated or started. Every detection does one or
    the other, so every entry is a valid (positive) id; -1 never appears.
matched : numpy.ndarray of bool, shape (N,)
    True where the detection updated an existing track, False where it started a new one.
confirmed : numpy.ndarray of bool, shape (N,)
    Whether the detection's track is confirmed after this step: the detections agrimot-track
    writes to its MOTChallenge output (--mot).
births : numpy.ndarray of int64, shape (B,)
    Ids of the tracks this step started, increasing.
removals : numpy.ndarray of int64, shape (R,)
    Ids of the tracks this step removed (tentative tracks that missed, confirmed ones past
    max_misses), increasing.
)doc");
  frame.attr("__module__") = "agrimot";
  frame.def_readonly("frame", &FrameArrays::frame, "The tracker's frame counter for this step.")
      .def_readonly("detection_track_ids", &FrameArrays::detection_track_ids,
                    "For each detection, the id of the track it updated or started (int64, (N,)).")
      .def_readonly("matched", &FrameArrays::matched,
                    "True where the detection updated an existing track (bool, (N,)).")
      .def_readonly("confirmed", &FrameArrays::confirmed,
                    "Whether each detection's track is confirmed after the step (bool, (N,)).")
      .def_readonly("births", &FrameArrays::births,
                    "Ids of the tracks started by the step, increasing (int64).")
      .def_readonly("removals", &FrameArrays::removals,
                    "Ids of the tracks removed by the step, increasing (int64).")
      .def(
          "__len__", [](const FrameArrays& r) { return r.detection_track_ids.size(); },
          "The number of detections of the step.")
      .def("__repr__", [](const FrameArrays& r) {
        return "agrimot.FrameResult(frame=" + std::to_string(r.frame) +
               ", detections=" + std::to_string(r.detection_track_ids.size()) +
               ", births=" + std::to_string(r.births.size()) +
               ", removals=" + std::to_string(r.removals.size()) + ")";
      });

  py::class_<TrackArrays> tracks(m, "TrackArrays", R"doc(The world model as numpy arrays.

One row per track, M tracks, in increasing id order.

Attributes
----------
frame : int
    The tracker's frame counter when the tracks were read.
ids : numpy.ndarray of int64, shape (M,)
    Track ids: positive, increasing in order of birth, never reused.
status : numpy.ndarray of uint8, shape (M,)
    Tracker.TENTATIVE (0) or Tracker.CONFIRMED (1).
means : numpy.ndarray of float64, shape (M, 3)
    Position means in the world (robot) frame, metres.
covs : numpy.ndarray of float64, shape (M, 3, 3)
    Position covariances, m^2, predicted to the current frame.
labels : numpy.ndarray of int64, shape (M,)
    Class of each track's last associated detection.
boxes : numpy.ndarray of float64, shape (M, 4)
    Image box of the last associated detection as x, y, w, h: top-left corner, width, height
    (pixels), as given to Tracker.step.
scores : numpy.ndarray of float64, shape (M,)
    Score of the last associated detection.
hits : numpy.ndarray of int64, shape (M,)
    Frames with an associated detection, birth included.
consecutive_hits : numpy.ndarray of int64, shape (M,)
    Associations in the unbroken run that ends at the current frame (0 after a miss).
misses : numpy.ndarray of int64, shape (M,)
    Frames missed since the last association.
age : numpy.ndarray of int64, shape (M,)
    Frames since birth (0 on the frame of birth).
last_frame : numpy.ndarray of int64, shape (M,)
    The tracker's frame counter at the last association.
)doc");
  tracks.attr("__module__") = "agrimot";
  tracks.def_readonly("frame", &TrackArrays::frame, "The tracker's frame counter.")
      .def_readonly("ids", &TrackArrays::ids, "Track ids, increasing (int64, (M,)).")
      .def_readonly("status", &TrackArrays::status,
                    "Tracker.TENTATIVE (0) or Tracker.CONFIRMED (1) (uint8, (M,)).")
      .def_readonly("means", &TrackArrays::means, "Position means, metres (float64, (M, 3)).")
      .def_readonly("covs", &TrackArrays::covs, "Position covariances, m^2 (float64, (M, 3, 3)).")
      .def_readonly("labels", &TrackArrays::labels,
                    "Class of the last associated detection (int64, (M,)).")
      .def_readonly("boxes", &TrackArrays::boxes,
                    "Box of the last associated detection: x, y, w, h (float64, (M, 4)).")
      .def_readonly("scores", &TrackArrays::scores,
                    "Score of the last associated detection (float64, (M,)).")
      .def_readonly("hits", &TrackArrays::hits, "Frames with an association (int64, (M,)).")
      .def_readonly("consecutive_hits", &TrackArrays::consecutive_hits,
                    "Associations in the run ending at the current frame (int64, (M,)).")
      .def_readonly("misses", &TrackArrays::misses,
                    "Frames missed since the last association (int64, (M,)).")
      .def_readonly("age", &TrackArrays::age, "Frames since birth (int64, (M,)).")
      .def_readonly("last_frame", &TrackArrays::last_frame,
                    "Frame counter at the last association (int64, (M,)).")
      .def(
          "__len__", [](const TrackArrays& t) { return t.ids.size(); }, "The number of tracks.")
      .def("__repr__", [](const TrackArrays& t) {
        return "agrimot.TrackArrays(frame=" + std::to_string(t.frame) +
               ", tracks=" + std::to_string(t.ids.size()) + ")";
      });
}

}  // namespace agrimot_python
