#pragma once
/// \file
/// The world model of the paper (§2.4): tracks kept by Kalman filters, associated with each frame's
/// detections by a gated minimum-cost assignment, with a tentative/confirmed lifecycle.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <mutex>
#include <string>
#include <vector>

#include "agrimot/core/detail/vector_headroom.hpp"
#include "agrimot/core/error.hpp"
#include "agrimot/core/small_cholesky.hpp"
#include "agrimot/core/validation.hpp"
#include "agrimot/filter/constant_position.hpp"
#include "agrimot/filter/constant_velocity.hpp"
#include "agrimot/filter/motion_model.hpp"
#include "agrimot/track/cost_model.hpp"
#include "agrimot/track/detail/catch_up_lock.hpp"
#include "agrimot/track/detail/deferred_prediction.hpp"
#include "agrimot/track/detail/gated_assignment.hpp"
#include "agrimot/track/detail/spatial_index.hpp"
#include "agrimot/track/detection.hpp"
#include "agrimot/track/frame_result.hpp"
#include "agrimot/track/track.hpp"
#include "agrimot/track/tracker_config.hpp"
#include "agrimot/track/tracker_state.hpp"

namespace agrimot {

namespace detail {

inline void check_config(const TrackerConfig& c) {
  const auto fail = [](const char* what) {
    throw InvalidArgument(std::string("TrackerConfig: ") + what);
  };
  if (!(std::isfinite(c.gate) && c.gate > 0)) fail("gate must be finite and > 0");
  if (c.n_init < 0) fail("n_init must be >= 0");
  if (c.max_misses && *c.max_misses < 0) fail("max_misses must be >= 0");
  if (!(std::isfinite(c.process_noise) && c.process_noise >= 0)) {
    fail("process_noise must be finite and >= 0");
  }
  if (!(std::isfinite(c.covariance_floor) && c.covariance_floor >= 0)) {
    fail("covariance_floor must be finite and >= 0");
  }
  if (!(std::isfinite(c.recovery_gate) && (c.recovery_gate == 0 || c.recovery_gate >= c.gate))) {
    fail("recovery_gate must be 0 (off) or finite and >= gate");
  }
  if (!(std::isfinite(c.index_cell) && c.index_cell > 0)) fail("index_cell must be finite and > 0");
  if (c.max_pairs_per_frame < 1) fail("max_pairs_per_frame must be >= 1");
}

}  // namespace detail

/// Multi-object tracker over 3D detections. `Model` is a motion model policy (ConstantPosition for
/// static fruit, ConstantVelocity for moving objects, or a type of your own) whose state starts
/// with the 3D position; its requirements are listed in filter/motion_model.hpp and checked, each
/// with a sentence, when the tracker is instantiated. The scalar (float or double) is the model's.
///
/// The cost of a frame does not grow with the tracks far from the camera (docs/performance.md):
/// with a model whose prediction can be deferred, a track is predicted only when it is costed or
/// read, the spatial index finds the tracks that can pass the gate with each detection, and the
/// lifecycle needs no pass over all tracks. The world model is the same, to the last bit, as that
/// of a tracker that predicts and costs every track on every frame (TrackerConfig::spatial_index).
///
/// Const members (tracks(), find(), confirmed_count(), ...) may run concurrently with each other
/// on several threads, as for the standard library's containers; step() must not run
/// concurrently with any other member.
template <class Model>
class Tracker {
  static_assert(detail::TrackerModelRequirements<Model>::checked);
  // A model that fails the requirements is replaced here by one that meets them, so that the
  // sentences above are the only errors.
  using CheckedModel = detail::TrackerModelOr<Model, ConstantPosition<double, 3>>;

 public:
  /// The motion model.
  using ModelType = Model;
  /// The scalar of positions, covariances and stamps: the model's.
  using Scalar = typename CheckedModel::ScalarType;
  /// One object of the world model.
  using TrackType = Track<CheckedModel>;
  /// What step() takes.
  using DetectionType = Detection<Scalar>;

  /// A tracker whose motion model is default-constructed and given config.process_noise through
  /// Model::set_process_noise (a model without that member is built with the constructor below).
  explicit Tracker(const TrackerConfig& config = TrackerConfig::paper())
      : Tracker(config, model_from(config)) {}

  /// A tracker with an explicitly configured motion model (config.process_noise is not used).
  /// Throws InvalidArgument for a bad configuration or a model with bad noise parameters.
  Tracker(const TrackerConfig& config, const CheckedModel& model)
      : config_(checked(config)),
        model_(model),
        index_(static_cast<Scalar>(std::max(config.gate, config.recovery_gate)),
               static_cast<Scalar>(config.index_cell), noise_per_step(model),
               config.cost == CostModel::innovation) {
    model_.Q(Scalar(0));  // validates the model's noise parameters
  }

  /// A tracker that goes on from `state` (from state(), possibly of another process: see
  /// agrimot/io/tracker_state_json.hpp): on every later frame it gives the results and tracks, to
  /// the last bit, that the tracker the state was taken from gives. Throws InvalidArgument for a
  /// bad configuration or model (as the constructor above) or a state no tracker can be in (ids
  /// not increasing or not below next_id, frame numbers out of order, counters out of range, a
  /// tentative track that missed a frame, a non-finite or non-symmetric state, ...).
  explicit Tracker(const TrackerState<CheckedModel>& state) : Tracker(state.config, state.model) {
    restore(state);
  }

  /// The complete state, from which Tracker(const TrackerState&) builds a tracker that goes on
  /// exactly as this one. O(tracks); brings every track up to date, as tracks() does.
  TrackerState<CheckedModel> state() const {
    TrackerState<CheckedModel> out;
    out.config = config_;
    out.model = model_;
    out.frame = frame_;
    out.last_stamp = last_stamp_;
    out.next_id = next_id_;
    out.tracks.reserve(tracks_.size());
    for (const TrackType& t : tracks()) {
      typename TrackerState<CheckedModel>::TrackRecord r;
      r.id = t.id_;
      r.state = t.x_;
      r.label = t.label_;
      r.box = t.box_;
      r.score = t.score_;
      r.birth_frame = t.birth_frame_;
      r.last_frame = t.last_frame_;
      r.hits = t.hits_;
      r.run = t.run_;
      r.status = t.status_;
      out.tracks.push_back(r);
    }
    return out;
  }

  /// Processes one frame of detections taken at `stamp` (seconds, non-decreasing). An empty frame
  /// is a frame in which every track misses.
  ///
  /// All or nothing: when it throws, the tracker is as if it had not been called (tracks(),
  /// find(), frame(), confirmed_count(), the ids to come and every later step's results, to the
  /// last bit). It throws InvalidArgument for a bad stamp or a detection whose mean or covariance
  /// is not finite, symmetric and positive definite; NumericalError when a track's covariance,
  /// or its innovation covariance with a detection, is no longer positive definite in floating
  /// point (which validated input reaches only at extreme scales); InvalidArgument when a
  /// prediction meets a non-finite state (models predicted on every frame). Running out of memory
  /// (std::bad_alloc) is covered while the frame is worked out, not once it is being applied.
  FrameResult step(const std::vector<DetectionType>& detections, Scalar stamp) {
    FrameResult result;
    step(detections, stamp, result);
    return result;
  }

  /// As above, filling `result` so that its storage is reused from frame to frame: a frame like
  /// earlier ones then allocates nothing.
  void step(const std::vector<DetectionType>& detections, Scalar stamp, FrameResult& result) {
    check_frame(detections, stamp);
    result.clear();
    const Scalar dt = frame_ > 0 ? stamp - last_stamp_ : Scalar(0);
    // First everything that can fail, writing to tracks only what the undo log can take back,
    // then the rest, which cannot fail but for memory (see roll_back()).
    ++frame_;
    undo_.clear();
    try {
      if constexpr (!deferred) {
        for (std::uint32_t at = 0; at < tracks_.size(); ++at) {
          log_state(at);
          tracks_[at].predict(model_, dt);
        }
      }
      collect_candidates(detections);
      assignment_.solve_pass(static_cast<Scalar>(config_.gate), config_.gate_policy);
      if (config_.recovery_gate > 0) {
        assignment_.solve_pass(static_cast<Scalar>(config_.recovery_gate), GatePolicy::forbid);
      }
      update_associated(detections);
      detail::resize_with_headroom(result.detection_track, detections.size());
    } catch (...) {
      roll_back();
      throw;
    }
    last_stamp_ = stamp;
    result.frame = frame_;
    apply_associations(detections, result);
    remove_missed(result);
    start_tracks(detections, result);
  }

  /// The world model: every live track (tentative and confirmed), in increasing id order. The first
  /// call after a step brings every track not touched by it up to date (O(tracks)); tracks far
  /// from the camera are not predicted on each frame but here, with the same numbers.
  ///
  /// Safe to call from several threads at once (with each other and with find()): bringing the
  /// tracks up to date is done under a lock, once per frame, and a track already up to date is
  /// never written, so what one reader holds is not changed by another.
  const std::vector<TrackType>& tracks() const {
    if constexpr (deferred) {
      if (catch_up_.synced_frame() != frame_) {
        const std::lock_guard<std::mutex> lock(catch_up_.mutex());
        if (catch_up_.synced_frame() != frame_) {
          for (auto& track : tracks_) track.catch_up(model_, frame_);
          catch_up_.set_synced(frame_);
        }
      }
    }
    return tracks_;
  }

  /// The live track with this id, brought up to date, or null (O(log tracks)). Safe to call from
  /// several threads at once, like tracks().
  const TrackType* find(TrackId id) const {
    const auto it = std::lower_bound(tracks_.begin(), tracks_.end(), id,
                                     [](const TrackType& t, TrackId key) { return t.id() < key; });
    if (it == tracks_.end() || it->id() != id) return nullptr;
    if constexpr (deferred) {
      if (catch_up_.synced_frame() != frame_) {
        const std::lock_guard<std::mutex> lock(catch_up_.mutex());
        it->catch_up(model_, frame_);
      }
    }
    return &*it;
  }

  /// Number of confirmed tracks: the world model's object count.
  std::size_t confirmed_count() const noexcept { return confirmed_; }

  /// The configuration the tracker was built with.
  const TrackerConfig& config() const noexcept { return config_; }
  /// The motion model, with its noise parameters.
  const CheckedModel& model() const noexcept { return model_; }
  /// Frames processed so far.
  std::int64_t frame() const noexcept { return frame_; }

  /// Bytes the tracker keeps per live track besides the Track itself: its slot, the spatial
  /// index with its cell tables and agenda (elements in use; a vector's spare capacity, like that
  /// of the track list, is not counted). sizeof(TrackType) plus this is the memory of one track.
  double index_bytes_per_track() const noexcept {
    if (tracks_.empty()) return 0;
    const std::size_t bytes =
        (slot_of_.size() + position_of_.size() + row_of_slot_.size() + free_slots_.size()) *
            sizeof(std::uint32_t) +
        index_.bytes();
    return static_cast<double>(bytes) / static_cast<double>(tracks_.size());
  }

 private:
  static constexpr bool deferred = detail::DeferredPrediction<CheckedModel>::available;
  static_assert(!deferred || CheckedModel::state_dim == 3,
                "a model with deferred prediction (ConstantPosition) has the position as its whole "
                "state, which add_row() works on in a row's Gaussian<Scalar, 3>");
  static constexpr std::uint32_t none = std::numeric_limits<std::uint32_t>::max();

  static const TrackerConfig& checked(const TrackerConfig& config) {
    detail::check_config(config);
    return config;
  }

  static CheckedModel model_from(const TrackerConfig& config) {
    static_assert(has_set_process_noise_v<CheckedModel>,
                  "Tracker(config) gives config.process_noise to the motion model through "
                  "`void set_process_noise(ScalarType)`: give the model that member, or build the "
                  "tracker with Tracker(config, model).");
    CheckedModel model;
    if constexpr (has_set_process_noise_v<CheckedModel>) {
      model.set_process_noise(static_cast<Scalar>(config.process_noise));
    }
    return model;
  }

  static Scalar noise_per_step(const CheckedModel& model) {
    if constexpr (deferred) {
      return detail::DeferredPrediction<CheckedModel>::noise_per_step(model);
    } else {
      return Scalar(0);
    }
  }

  bool indexed() const noexcept { return deferred && config_.spatial_index; }

  void check_frame(const std::vector<DetectionType>& detections, Scalar stamp) const {
    if (!std::isfinite(stamp)) throw InvalidArgument("Tracker::step: stamp is not finite");
    if (frame_ > 0 && stamp < last_stamp_) {
      throw InvalidArgument("Tracker::step: stamp " + std::to_string(stamp) +
                            " is earlier than the previous frame's " + std::to_string(last_stamp_));
    }
    for (std::size_t j = 0; j < detections.size(); ++j) {
      const auto& d = detections[j];
      try {
        validate(d.position, "detection");
      } catch (const InvalidArgument&) {
        // Checked again under its full name: the text is built for a bad detection only.
        validate(d.position, ("detection " + std::to_string(j)).c_str());
        throw;
      }
      if (!std::isfinite(d.score) || !std::isfinite(d.box.x) || !std::isfinite(d.box.y) ||
          !std::isfinite(d.box.w) || !std::isfinite(d.box.h)) {
        throw InvalidArgument("Tracker::step: detection " + std::to_string(j) +
                              " has a non-finite score or box");
      }
    }
  }

  /// Candidate pairs of (track, detection) of the same label whose cost is within the widest gate,
  /// handed to the assignment; each track with a candidate becomes one of its rows.
  void collect_candidates(const std::vector<DetectionType>& detections) {
    const Scalar widest = static_cast<Scalar>(std::max(config_.gate, config_.recovery_gate));
    assignment_.reset(static_cast<int>(detections.size()), config_.max_pairs_per_frame);
    for (const std::uint32_t slot : row_slot_) row_of_slot_[slot] = none;
    row_slot_.clear();
    const auto cost_of = [&](int row, const DetectionType& d) {
      return detail::association_cost(config_.cost, row_position_[static_cast<std::size_t>(row)],
                                      row_llt_[static_cast<std::size_t>(row)], d.position);
    };
    if (indexed()) {
      index_.advance(frame_);
      index_.pairs(detections, frame_, [&](std::uint32_t slot, std::uint32_t j) {
        std::uint32_t row = row_of_slot_[slot];
        if (row == none) row = add_row(slot);
        const Scalar c = cost_of(static_cast<int>(row), detections[j]);
        if (c <= widest) assignment_.add(static_cast<int>(row), static_cast<int>(j), c);
      });
      return;
    }
    for (std::size_t i = 0; i < tracks_.size(); ++i) {
      const int row = static_cast<int>(add_row(slot_of_[i]));
      for (std::size_t j = 0; j < detections.size(); ++j) {
        if (detections[j].label != tracks_[i].label()) continue;
        const Scalar c = cost_of(row, detections[j]);
        if (c <= widest) assignment_.add(row, static_cast<int>(j), c);
      }
    }
  }

  /// Makes the track in `slot` a row of this frame's assignment: its position predicted to this
  /// frame and the Cholesky factor of its covariance.
  std::uint32_t add_row(std::uint32_t slot) {
    const TrackType& track = tracks_[position_of_[slot]];
    const auto row = static_cast<std::uint32_t>(assignment_.add_row(track.id()));
    if (row >= row_position_.size()) {
      detail::resize_with_headroom(row_position_, row + std::size_t{1});
      detail::resize_with_headroom(row_llt_, row + std::size_t{1});
    }
    // Written in place into storage kept from frame to frame, which a frame like earlier ones
    // then reuses without allocating.
    Gaussian<Scalar, 3>& predicted = row_position_[row];
    if constexpr (deferred) {
      // The track's state (all of it: a deferred model's state is the position) caught up to this
      // frame here, in the row, as Track::catch_up() would: the track is written at the commit.
      predicted = track.state();
      if (track.now_ < frame_) {
        detail::DeferredPrediction<CheckedModel>::apply(model_, predicted, frame_ - track.now_);
      }
    } else {
      predicted.mean = track.state().mean.template head<3>();
      predicted.cov = track.state().cov.template topLeftCorner<3, 3>();
    }
    SmallCholesky<Scalar, 3>& llt = row_llt_[row];
    llt.compute(predicted.cov);
    if (!llt.ok()) {
      throw NumericalError("Tracker: track " + std::to_string(track.id()) +
                           " lost positive definiteness");
    }
    row_of_slot_[slot] = row;
    row_slot_.push_back(slot);
    return row;
  }

  /// Fuses each matched detection into its track's state, the one step of a frame's work that
  /// can fail after costing (NumericalError): for a deferred model into the row's copy of the
  /// state, for others into the track, whose prediction step() has logged.
  void update_associated(const std::vector<DetectionType>& detections) {
    // By detection: most detections are matched, where many rows are not. The order of the
    // updates does not matter; each touches one track.
    for (std::size_t j = 0; j < detections.size(); ++j) {
      const int row = assignment_.col_to_row(static_cast<int>(j));
      if (row < 0) continue;
      if constexpr (deferred) {
        detail::update_finite(model_, row_position_[static_cast<std::size_t>(row)],
                              detections[j].position);
      } else {
        tracks_[position_of_[row_slot_[static_cast<std::size_t>(row)]]].update(model_,
                                                                               detections[j]);
      }
    }
  }

  /// Records the state of the track at position `at` before this frame's work changes it.
  void log_state(std::uint32_t at) {
    const TrackType& track = tracks_[at];
    undo_.emplace_back(track.x_, track.now_, at);
  }

  /// Takes back what a frame that failed has done: the tracks' states, from the last change to the
  /// first, and the frame counter.
  ///
  /// Why the tracker is then as if the frame had not been seen, to the last bit. Before the
  /// commit, step() writes (1) frame_; (2) with a model predicted on every frame, the state and
  /// `now` of every track (its prediction, then the Kalman update of the matched ones), each
  /// track logged in undo_ before its prediction; with a deferred model no track at all: the
  /// catch-ups and updates are worked out in the rows and copied into the tracks at the commit;
  /// (3) the per-frame scratch (assignment, rows, the index's probes), which every frame sets up
  /// afresh before reading it; and (4) index_.advance(frame). Restoring the log from its end puts
  /// every track's (state, now) back to the value it had before the frame; positions in tracks_
  /// do not move before the commit, so each entry names its track. As for (4): advance(f) only
  /// moves tracks between the index's levels and builds the grid, and leaves every track's next
  /// move due after f, so that a second advance(f) does nothing; the only frame a tracker rolled
  /// back from f can process next is f again, whose advance(f) then finds the index exactly as a
  /// tracker that never failed leaves it after its own advance(f). So every later frame sees the
  /// same tracks, index and counters as in a tracker that was never given the bad frame.
  void roll_back() noexcept {
    for (auto it = undo_.rbegin(); it != undo_.rend(); ++it) {
      TrackType& track = tracks_[it->at];
      track.x_ = it->state;
      track.now_ = it->now;
    }
    undo_.clear();
    --frame_;
  }

  /// Commits the rows' states (deferred models) and the associations of update_associated().
  void apply_associations(const std::vector<DetectionType>& detections, FrameResult& result) {
    if constexpr (deferred) {
      // Every row, matched or not, is caught up, as the costing found it: a track costed on
      // every frame then never has more than one frame to catch up.
      for (std::size_t row = 0; row < row_slot_.size(); ++row) {
        TrackType& track = tracks_[position_of_[row_slot_[row]]];
        track.x_ = row_position_[row];
        track.now_ = frame_;
      }
    }
    for (std::size_t j = 0; j < detections.size(); ++j) {
      const int row = assignment_.col_to_row(static_cast<int>(j));
      if (row < 0) continue;
      const std::uint32_t slot = row_slot_[static_cast<std::size_t>(row)];
      TrackType& track = tracks_[position_of_[slot]];
      track.associated(detections[j], frame_);
      if (config_.covariance_floor > 0) {
        track.floor_position_covariance(static_cast<Scalar>(config_.covariance_floor));
      }
      if (!track.confirmed() && track.consecutive_hits() > config_.n_init) {
        track.confirm();
        ++confirmed_;
      }
      result.detection_track[j] = track.id();
      touched(slot, track);
    }
  }

  /// Tells the index and the expiry agenda about a track born or updated on this frame.
  void touched(std::uint32_t slot, const TrackType& track) {
    if (indexed()) index_.set(slot, track.position(), track.label(), frame_);
    if (config_.max_misses) expiry_.push_back({frame_, slot, track.id()});
  }

  /// Removes the tentative tracks that missed this frame (each tentative track is in the short
  /// list tentative_) and the confirmed ones whose misses now exceed max_misses (each has an entry
  /// in expiry_, in frame order, from its last association).
  void remove_missed(FrameResult& result) {
    removed_.clear();
    std::size_t kept = 0;
    for (const std::uint32_t slot : tentative_) {
      const TrackType& track = tracks_[position_of_[slot]];
      if (track.last_frame() != frame_) {
        removed_.push_back(slot);
      } else if (!track.confirmed()) {
        tentative_[kept++] = slot;
      }
    }
    tentative_.resize(kept);
    if (config_.max_misses) expire(static_cast<std::int64_t>(*config_.max_misses));
    if (removed_.empty()) return;

    std::uint32_t first = none;
    for (const std::uint32_t slot : removed_) {
      const std::uint32_t at = position_of_[slot];
      const TrackType& track = tracks_[at];
      result.removals.push_back(track.id());
      if (track.confirmed()) --confirmed_;
      if (indexed()) index_.erase(slot);
      position_of_[slot] = none;
      free_slots_.push_back(slot);
      first = std::min(first, at);
    }
    std::sort(result.removals.begin(), result.removals.end());
    // Only the tracks after the first removed one move: tentative tracks are among the youngest,
    // and a confirmed track expires max_misses frames after it was last seen, so what moves is
    // about the tracks born since then.
    std::size_t write = first;
    for (std::size_t read = first; read < tracks_.size(); ++read) {
      const std::uint32_t slot = slot_of_[read];
      if (position_of_[slot] == none) continue;
      if (write != read) {
        tracks_[write] = tracks_[read];
        slot_of_[write] = slot;
        position_of_[slot] = static_cast<std::uint32_t>(write);
      }
      ++write;
    }
    tracks_.erase(tracks_.begin() + static_cast<std::ptrdiff_t>(write), tracks_.end());
    slot_of_.resize(write);
  }

  /// Finds the confirmed tracks last associated exactly max_misses + 1 frames ago.
  void expire(std::int64_t max_misses) {
    const std::int64_t last_seen = frame_ - max_misses - 1;
    for (; expiry_head_ < expiry_.size() && expiry_[expiry_head_].frame <= last_seen;
         ++expiry_head_) {
      const Expiry& e = expiry_[expiry_head_];
      const std::uint32_t at = position_of_[e.slot];
      if (at == none || tracks_[at].id() != e.id) continue;  // removed since
      const TrackType& track = tracks_[at];
      if (track.confirmed() && track.last_frame() == e.frame) removed_.push_back(e.slot);
    }
    if (2 * expiry_head_ > expiry_.size()) {
      expiry_.erase(expiry_.begin(), expiry_.begin() + static_cast<std::ptrdiff_t>(expiry_head_));
      expiry_head_ = 0;
    }
  }

  void start_tracks(const std::vector<DetectionType>& detections, FrameResult& result) {
    const TrackStatus status =
        config_.n_init == 0 ? TrackStatus::confirmed : TrackStatus::tentative;
    for (std::size_t j = 0; j < detections.size(); ++j) {
      if (assignment_.col_to_row(static_cast<int>(j)) != -1) continue;
      const std::uint32_t slot = new_slot();
      position_of_[slot] = static_cast<std::uint32_t>(tracks_.size());
      slot_of_.push_back(slot);
      tracks_.emplace_back(next_id_, model_, detections[j], frame_, status);
      TrackType& track = tracks_.back();
      if (config_.covariance_floor > 0) {
        track.floor_position_covariance(static_cast<Scalar>(config_.covariance_floor));
      }
      if (track.confirmed()) {
        ++confirmed_;
      } else {
        tentative_.push_back(slot);
      }
      touched(slot, track);
      result.detection_track[j] = next_id_;
      result.births.push_back(next_id_);
      ++next_id_;
    }
  }

  std::uint32_t new_slot() {
    if (!free_slots_.empty()) {
      const std::uint32_t slot = free_slots_.back();
      free_slots_.pop_back();
      return slot;
    }
    position_of_.push_back(none);
    row_of_slot_.push_back(none);
    return static_cast<std::uint32_t>(position_of_.size() - 1);
  }

  /// Sets up the tracks and bookkeeping of `state` in a tracker built with its config and model.
  void restore(const TrackerState<CheckedModel>& state) {
    check_state(state);
    frame_ = state.frame;
    last_stamp_ = state.last_stamp;
    next_id_ = state.next_id;
    tracks_.reserve(state.tracks.size());
    // Slots as a fresh tracker would give them: which slot a track has is seen by nothing but
    // the order in which the index visits tracks, on which no result depends (the assignment
    // ranks its rows by id and its sub-problems are dense).
    for (const auto& r : state.tracks) {
      const auto slot = static_cast<std::uint32_t>(tracks_.size());
      tracks_.push_back(TrackType(r, frame_));
      slot_of_.push_back(slot);
      position_of_.push_back(slot);
      row_of_slot_.push_back(none);
      const TrackType& track = tracks_.back();
      if (track.confirmed()) {
        ++confirmed_;
      } else {
        tentative_.push_back(slot);
      }
      // The index keeps a bound on each track's spread from a frame at which it knew the
      // covariance: here the tracker's frame, to which the state is predicted. From there the
      // bound grows as the deferred prediction does, so it holds as the one set at the last
      // update would; only which tracks are visited beyond those that pass the gate can differ.
      if (indexed()) index_.set(slot, track.position(), track.label(), frame_);
    }
    if (config_.max_misses) {
      // Only a track's last association can expire it, and it is the only entry of the original
      // agenda that can remove a live track (expire() checks last_frame): one entry per track, in
      // frame order.
      for (std::uint32_t slot = 0; slot < tracks_.size(); ++slot) {
        expiry_.push_back({tracks_[slot].last_frame(), slot, tracks_[slot].id()});
      }
      std::stable_sort(expiry_.begin(), expiry_.end(),
                       [](const Expiry& a, const Expiry& b) { return a.frame < b.frame; });
    }
    if constexpr (deferred) catch_up_.set_synced(frame_);
  }

  /// Throws InvalidArgument unless `state` is one a tracker with its config can be in.
  static void check_state(const TrackerState<CheckedModel>& state) {
    const auto fail = [](const std::string& what) {
      throw InvalidArgument("TrackerState: " + what);
    };
    if (state.frame < 0) fail("frame must be >= 0");
    if (!std::isfinite(state.last_stamp)) fail("last_stamp must be finite");
    if (state.frame == 0 && !state.tracks.empty()) fail("tracks before the first frame");
    TrackId previous = 0;
    for (std::size_t i = 0; i < state.tracks.size(); ++i) {
      const auto& r = state.tracks[i];
      const std::string name = "track " + std::to_string(i) + " (id " + std::to_string(r.id) + ")";
      if (r.id <= previous) fail(name + ": ids must be positive and increasing");
      if (r.id >= state.next_id) fail(name + ": id must be below next_id");
      previous = r.id;
      if (!(1 <= r.birth_frame && r.birth_frame <= r.last_frame && r.last_frame <= state.frame)) {
        fail(name + ": needs 1 <= birth_frame <= last_frame <= frame");
      }
      const std::int64_t span = r.last_frame - r.birth_frame + 1;
      if (!(1 <= r.run && r.run <= r.hits && r.hits <= span)) {
        fail(name + ": needs 1 <= run <= hits <= last_frame - birth_frame + 1");
      }
      if (r.status != TrackStatus::tentative && r.status != TrackStatus::confirmed) {
        fail(name + ": unknown status");
      }
      if (r.status == TrackStatus::tentative &&
          (state.config.n_init == 0 || r.last_frame != state.frame || r.hits != span ||
           r.run != r.hits || r.run > state.config.n_init)) {
        fail(name +
             ": a tentative track is associated on every frame since its birth, n_init "
             "times at most");
      }
      if (r.status == TrackStatus::confirmed && state.config.max_misses &&
          state.frame - r.last_frame > *state.config.max_misses) {
        fail(name + ": missed more than max_misses frames");
      }
      if (!r.state.mean.allFinite() || !r.state.cov.allFinite()) {
        fail(name + ": the state is not finite");
      }
      // As symmetric as a detection's covariance must be: a track's starts as one.
      const Scalar bound = default_symmetry_tolerance<Scalar>() * r.state.cov.cwiseAbs().maxCoeff();
      if (!((r.state.cov - r.state.cov.transpose()).cwiseAbs().maxCoeff() <= bound)) {
        fail(name + ": the state's covariance is not symmetric");
      }
      if (!std::isfinite(r.score) || !std::isfinite(r.box.x) || !std::isfinite(r.box.y) ||
          !std::isfinite(r.box.w) || !std::isfinite(r.box.h)) {
        fail(name + ": non-finite score or box");
      }
    }
    if (state.next_id < 1) fail("next_id must be >= 1");
  }

  /// A track's state before the current frame changed it, to restore if the frame fails.
  struct Undo {
    Undo(const typename TrackType::State& x, std::int64_t frame, std::uint32_t position)
        : state(x), now(frame), at(position) {}
    typename TrackType::State state;
    std::int64_t now;
    std::uint32_t at;  ///< position in tracks_
  };

  /// A confirmed track's last association, to check max_misses frames later.
  struct Expiry {
    std::int64_t frame;
    std::uint32_t slot;
    TrackId id;
  };

  TrackerConfig config_;
  CheckedModel model_;
  /// In id order. Mutable: reading brings deferred predictions up to date (tracks(), find()),
  /// under catch_up_'s lock.
  mutable std::vector<TrackType> tracks_;
  mutable detail::CatchUpLock catch_up_;
  TrackId next_id_ = 1;
  std::int64_t frame_ = 0;
  Scalar last_stamp_ = 0;
  std::size_t confirmed_ = 0;

  // Each track has a slot, a number that stays while it lives (tracks_ positions shift when
  // tracks are removed): the index, the lists below and the assignment name tracks by slot.
  std::vector<std::uint32_t> slot_of_;      ///< per position in tracks_
  std::vector<std::uint32_t> position_of_;  ///< per slot; none when free
  std::vector<std::uint32_t> free_slots_;
  std::vector<std::uint32_t> tentative_;  ///< slots of the tentative tracks
  std::vector<Expiry> expiry_;            ///< in frame order; used with max_misses only
  std::size_t expiry_head_ = 0;
  detail::SpatialIndex<Scalar> index_;

  // Per-step scratch, kept to reuse its storage.
  detail::GatedAssignment<Scalar> assignment_;
  std::vector<std::uint32_t> row_of_slot_;         ///< per slot: its row this frame, or none
  std::vector<std::uint32_t> row_slot_;            ///< per row: its slot
  std::vector<Gaussian<Scalar, 3>> row_position_;  ///< per row (entries past the rows unused)
  std::vector<SmallCholesky<Scalar, 3>> row_llt_;
  std::vector<std::uint32_t> removed_;
  std::vector<Undo> undo_;  ///< this frame's changes to track states, in order
};

/// Tracker of static objects (fruit) in double precision: the paper's world model.
using Tracker3d = Tracker<ConstantPosition<double, 3>>;
/// Tracker of static objects in single precision, for memory-bound world models.
using Tracker3f = Tracker<ConstantPosition<float, 3>>;
/// Tracker of moving objects with a constant-velocity model.
using TrackerCv3d = Tracker<ConstantVelocity<double, 3>>;
/// Tracker of moving objects with a constant-velocity model, in single precision.
using TrackerCv3f = Tracker<ConstantVelocity<float, 3>>;

}  // namespace agrimot
