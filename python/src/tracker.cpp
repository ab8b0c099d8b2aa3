// agrimot.Tracker: the double-precision constant-position 3D tracker (agrimot::Tracker3d, the one
// agrimot-track runs) from numpy, with copies and pickling through its complete state.
#include "agrimot/track/tracker.hpp"
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <cstdint>
#include <limits>
#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>
#include "agrimot/core/error.hpp"
#include "agrimot/io/tracker_state_json.hpp"
#include "bindings.hpp"
#include "tracker_arrays.hpp"
#include "tracker_config.hpp"

namespace py = pybind11;

namespace agrimot_python {
namespace {

/// A tracker shared with Python. step() runs without the GIL, so another Python thread may call
/// the same tracker meanwhile: every member goes through `mutex`.
struct TrackerHandle {
  explicit TrackerHandle(agrimot::Tracker3d t) : tracker(std::move(t)) {}

  agrimot::Tracker3d tracker;
  std::mutex mutex;
};

/// Locks `mutex` from a thread that holds the GIL. While it waits it lets the other threads run,
/// among them the one that holds the lock (in a step, without the GIL); the thread holding the
/// lock never waits for the GIL before it lets go, so the two cannot deadlock.
std::unique_lock<std::mutex> lock_holding_gil(std::mutex& mutex) {
  std::unique_lock<std::mutex> lock(mutex, std::try_to_lock);
  if (!lock.owns_lock()) {
    const py::gil_scoped_release release;
    lock.lock();
  }
  return lock;
}

/// The text of `self`'s state: an "agrimot-tracker-state" version 1 file.
std::string state_text(TrackerHandle& self) {
  const auto lock = lock_holding_gil(self.mutex);
  return agrimot::io::tracker_state_file_text(self.tracker.state());
}

/// The tracker whose state is `text` (as state_text() or agrimot-track --state write it), named
/// `name` in errors. ParseError for text that is cut short, corrupted (the checksum), not a state
/// of this tracker's model, or a state no tracker can be in.
std::unique_ptr<TrackerHandle> from_state_text(const std::string& text, const std::string& name) {
  const auto state =
      agrimot::io::tracker_state_from_text<agrimot::Tracker3d::ModelType>(text, name);
  // Ids reach Python as int64.
  if (state.next_id > static_cast<agrimot::TrackId>(std::numeric_limits<std::int64_t>::max())) {
    throw agrimot::ParseError(name, 0, "next_id is beyond the int64 track ids of agrimot.Tracker");
  }
  return std::make_unique<TrackerHandle>(agrimot::Tracker3d(state));
}

/// An independent tracker with the same world model, counters and settings.
std::unique_ptr<TrackerHandle> copy_of(TrackerHandle& self) {
  const auto lock = lock_holding_gil(self.mutex);
  return std::make_unique<TrackerHandle>(self.tracker);
}

FrameArrays step(TrackerHandle& self, const py::object& means, const py::object& covs, double stamp,
                 const py::object& boxes, const py::object& labels, const py::object& scores) {
  const std::vector<agrimot::Detection3d> detections =
      detections_from_arrays(means, covs, boxes, labels, scores);
  agrimot::FrameResult result;
  std::vector<std::uint8_t> confirmed(detections.size());
  {
    const py::gil_scoped_release release;
    const std::lock_guard<std::mutex> lock(self.mutex);
    self.tracker.step(detections, stamp, result);
    for (std::size_t j = 0; j < detections.size(); ++j) {
      const auto* track = self.tracker.find(result.detection_track[j]);
      confirmed[j] = track != nullptr && track->confirmed() ? 1 : 0;
    }
  }
  return frame_arrays(result, confirmed);
}

constexpr const char* class_doc =
    R"doc(Multi-object tracker of static 3D objects (fruit): the paper's world model (§2.4).

Each track is a Gaussian position kept by a Kalman filter with a constant-position motion model
(double precision: agrimot::Tracker3d, the tracker agrimot-track runs), with the class, image box
and score of its last associated detection and its lifecycle counters. Each step predicts the
tracks (P += q I per step, whatever the time between stamps), costs every (track, detection)
pair of the same label by a squared Mahalanobis distance, forbids pairs beyond the chi-square
gate, solves the assignment exactly, updates the matched tracks (Joseph form) and starts a
tentative track from every unmatched detection. See docs/tracking.md.

Parameters
----------
preset : str, default "recommended"
    The starting settings: one of Tracker.presets(), "paper" (exactly the paper) or
    "recommended" (innovation cost, chi2(0.99) gate with a chi2(0.9999) recovery pass, a (1 mm)^2
    covariance floor, process noise (0.3 mm)^2 per step).
**overrides
    Settings replaced in the preset, by the names of agrimot::TrackerConfig:

    - cost : {"paper", "innovation"} -- covariance of the association cost: the track's alone
      (eq. 2 of the paper) or the innovation S = P + R.
    - gate_policy : {"forbid", "unassigned_cost"} -- how the gate enters the assignment.
    - gate : float -- largest squared Mahalanobis cost of an allowed pair (> 0).
    - n_init : int -- consecutive associations after birth before a track is confirmed
      (>= 0; 0 confirms at birth).
    - max_misses : int or None -- consecutive misses after which a confirmed track is deleted
      (>= 0); None keeps confirmed tracks for ever.
    - process_noise : float -- variance q (m^2) added to each axis per step (>= 0).
    - covariance_floor : float -- least variance (m^2) of a track along any axis; 0 disables it.
    - recovery_gate : float -- gate of a second assignment between what the first left
      unmatched; 0 disables it, else >= gate.
    - spatial_index : bool -- look only at tracks that can pass the gate (same results).
    - index_cell : float -- edge (m) of the spatial index's finest cells (> 0; speed only).
    - max_pairs_per_frame : int -- most gated pairs one frame keeps (>= 1).

Raises
------
TypeError
    For a keyword that is not a setting, or a value of the wrong type.
agrimot.InvalidArgument
    For an unknown preset or a value the tracker rejects (a negative gate, ...).

Notes
-----
copy.copy, copy.deepcopy and Tracker.copy() give independent trackers; pickling goes through the
tracker's complete state (Tracker.state_text), so an unpickled tracker continues bit for bit as
the original. The methods may be called from several threads: step() releases the GIL while it
runs, and calls on one tracker are serialised.
)doc";

constexpr const char* step_doc = R"doc(Processes one frame of N detections taken at time `stamp`.

Parameters
----------
means : array_like, shape (N, 3)
    Detection position means in the world frame (metres). Any real dtype, any memory layout.
covs : array_like, shape (N, 3, 3)
    Detection position covariances R (m^2): finite, symmetric, positive definite.
stamp : float
    Time of the frame (seconds): finite and not earlier than the previous frame's.
boxes : array_like, shape (N, 4), optional
    Image boxes as x, y, w, h: top-left corner, width and height in pixels (finite). Default: a
    zero box.
labels : array_like, shape (N,), optional
    Classes: whole numbers in the range of a C++ int (integer or float dtype). Only detections
    and tracks of the same label are associated. Default: 0.
scores : array_like, shape (N,), optional
    Detector scores (finite). Default: 1.

N = 0 (arrays of shape (0, 3) and (0, 3, 3), or empty lists) is a frame in which every track
misses: it advances the frame counter, tentative tracks are removed and confirmed ones count a
miss.

Returns
-------
FrameResult
    Per detection the id of the track it updated or started (`detection_track_ids`), whether it
    updated one (`matched`) and whether that track is now confirmed (`confirmed`), and the ids of
    the tracks born and removed.

Raises
------
agrimot.InvalidArgument
    For arrays of the wrong shape or of N above Tracker.MAX_DETECTIONS_PER_STEP, a non-finite
    value, a covariance that is not symmetric or not positive definite, a label that is not a
    whole number, or a stamp earlier than the previous one.
TypeError
    For an array whose dtype is not real (complex, object, str).
agrimot.NumericalError
    When a covariance is no longer positive definite in floating point (extreme scales only).

Notes
-----
All or nothing: when it raises, the tracker is exactly as before the call. Releases the GIL while
the tracker works on the frame (after reading the arrays, before building the result).
)doc";

constexpr const char* tracks_doc =
    R"doc(The world model as arrays: every live track, or the confirmed ones only, by id.

Parameters
----------
confirmed_only : bool, default False
    Return only the confirmed tracks (the reported world model) instead of every live track.

Returns
-------
TrackArrays
    One array per field (ids, status, means, covs, labels, boxes, scores, hits,
    consecutive_hits, misses, age, last_frame), one row per track; no Python object per track.
    The arrays are copies: later steps do not change them.
)doc";

constexpr const char* state_text_doc = R"doc(The tracker's complete state as text.

An "agrimot-tracker-state" version 1 file (JSON with a checksum; docs/dataset-format.md), as
agrimot-track --state writes it. Tracker.from_state_text, and agrimot-track --resume from a file
holding it, go on exactly as this tracker would.

Returns
-------
str
)doc";

constexpr const char* from_state_text_doc = R"doc(The tracker whose state is `text`.

`text` comes from Tracker.state_text or agrimot-track --state. The tracker gives, on every later
frame, the results and tracks that the tracker the state was taken from gives, to the last bit.
Its settings are those in the text.

Parameters
----------
text : str
    An "agrimot-tracker-state" version 1 file's content.

Returns
-------
Tracker

Raises
------
agrimot.ParseError
    For text that is cut short or corrupted (its checksum), of another version or motion model,
    or holding a state no tracker can be in.
)doc";

}  // namespace

void bind_tracker(py::module_& m) {
  bind_tracker_arrays(m);
  py::class_<TrackerHandle> cls(m, "Tracker", class_doc);
  cls.attr("__module__") = "agrimot";
  cls.attr("TENTATIVE") = 0;
  cls.attr("CONFIRMED") = 1;
  cls.attr("MAX_DETECTIONS_PER_STEP") = max_detections_per_step;
  cls.def(py::init([](const std::string& preset, const py::kwargs& overrides) {
            return std::make_unique<TrackerHandle>(
                agrimot::Tracker3d(tracker_config_from(preset, overrides)));
          }),
          py::arg("preset") = "recommended")
      .def_static("presets", &tracker_preset_names,
                  "The names of the presets Tracker(preset=...) takes: ('paper', 'recommended').")
      .def("step", &step, py::arg("means"), py::arg("covs"), py::arg("stamp"),
           py::arg("boxes") = py::none(), py::arg("labels") = py::none(),
           py::arg("scores") = py::none(), step_doc)
      .def(
          "tracks",
          [](TrackerHandle& self, bool confirmed_only) {
            const auto lock = lock_holding_gil(self.mutex);
            return track_arrays(self.tracker, confirmed_only);
          },
          py::arg("confirmed_only") = false, tracks_doc)
      .def_property_readonly(
          "config",
          [](TrackerHandle& self) {
            const auto lock = lock_holding_gil(self.mutex);
            return tracker_config_dict(self.tracker.config());
          },
          "The settings as a dict by their C++ names (a new dict on each read): "
          "Tracker(**tracker.config) builds a tracker with the same settings.")
      .def_property_readonly(
          "frame",
          [](TrackerHandle& self) {
            const auto lock = lock_holding_gil(self.mutex);
            return self.tracker.frame();
          },
          "Frames processed so far.")
      .def_property_readonly(
          "confirmed_count",
          [](TrackerHandle& self) {
            const auto lock = lock_holding_gil(self.mutex);
            return self.tracker.confirmed_count();
          },
          "Number of confirmed tracks: the world model's object count.")
      .def(
          "__len__",
          [](TrackerHandle& self) {
            const auto lock = lock_holding_gil(self.mutex);
            return self.tracker.tracks().size();
          },
          "Number of live tracks, tentative and confirmed.")
      .def("__repr__",
           [](TrackerHandle& self) {
             const auto lock = lock_holding_gil(self.mutex);
             return "agrimot.Tracker(frame=" + std::to_string(self.tracker.frame()) +
                    ", tracks=" + std::to_string(self.tracker.tracks().size()) +
                    ", confirmed=" + std::to_string(self.tracker.confirmed_count()) + ")";
           })
      .def("copy", &copy_of,
           "An independent tracker with the same world model, counters and settings.")
      .def("__copy__", &copy_of, "As Tracker.copy().")
      .def(
          "__deepcopy__",
          [](TrackerHandle& self, const py::object& /*memo*/) { return copy_of(self); },
          py::arg("memo"), "As Tracker.copy(): a tracker holds no Python objects.")
      .def("state_text", &state_text, state_text_doc)
      .def_static(
          "from_state_text",
          [](const std::string& text) { return from_state_text(text, "<state text>"); },
          py::arg("text"), from_state_text_doc)
      .def(py::pickle([](TrackerHandle& self) { return state_text(self); },
                      [](const std::string& text) {
                        return from_state_text(text, "<agrimot.Tracker pickle>");
                      }));
}

}  // namespace agrimot_python
