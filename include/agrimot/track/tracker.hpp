#pragma once
/// \file
/// The world model of the paper (§2.4): tracks kept by Kalman filters, associated with each frame's
/// detections by a gated minimum-cost assignment, with a tentative/confirmed lifecycle.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Cholesky>

#include "agrimot/assign/solve_assignment.hpp"
#include "agrimot/core/error.hpp"
#include "agrimot/core/validation.hpp"
#include "agrimot/filter/constant_position.hpp"
#include "agrimot/filter/constant_velocity.hpp"
#include "agrimot/track/cost_model.hpp"
#include "agrimot/track/detection.hpp"
#include "agrimot/track/frame_result.hpp"
#include "agrimot/track/track.hpp"
#include "agrimot/track/tracker_config.hpp"

namespace agrimot {

namespace detail {

template <class Scalar, int N>
void set_process_noise(ConstantPosition<Scalar, N>& model, Scalar q) {
  model.q = q;
}
template <class Scalar, int N>
void set_process_noise(ConstantVelocity<Scalar, N>& model, Scalar psd) {
  model.acceleration_psd = psd;
}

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
}

}  // namespace detail

/// Multi-object tracker over 3D detections. `Model` is a motion model policy (ConstantPosition for
/// static fruit, ConstantVelocity for moving objects) whose state starts with the 3D position.
template <class Scalar, class Model>
class Tracker {
 public:
  using TrackType = Track<Scalar, Model>;
  using DetectionType = Detection<Scalar>;

  /// A tracker whose motion model takes its process noise from `config`.
  explicit Tracker(const TrackerConfig& config = TrackerConfig::paper())
      : Tracker(config, model_from(config)) {}

  /// A tracker with an explicitly configured motion model (config.process_noise is not used).
  Tracker(const TrackerConfig& config, const Model& model) : config_(config), model_(model) {
    detail::check_config(config_);
  }

  /// Processes one frame of detections taken at `stamp` (seconds, non-decreasing). Throws
  /// InvalidArgument, before changing anything, for a bad stamp or a detection whose mean or
  /// covariance is not finite, symmetric and positive definite. An empty frame is a frame in
  /// which every track misses.
  FrameResult step(const std::vector<DetectionType>& detections, Scalar stamp) {
    FrameResult result;
    step(detections, stamp, result);
    return result;
  }

  /// As above, filling `result` so that its storage is reused from frame to frame.
  void step(const std::vector<DetectionType>& detections, Scalar stamp, FrameResult& result) {
    check_frame(detections, stamp);
    result.clear();
    if (frame_ > 0) {
      for (auto& track : tracks_) track.predict(model_, stamp - last_stamp_);
    }
    last_stamp_ = stamp;
    result.frame = ++frame_;

    associate(detections);
    apply_associations(detections, result);
    remove_missed(result);
    start_tracks(detections, result);
  }

  /// The world model: every live track (tentative and confirmed), in increasing id order.
  const std::vector<TrackType>& tracks() const noexcept { return tracks_; }
  /// The live track with this id, or null.
  const TrackType* find(TrackId id) const noexcept {
    const auto it = std::lower_bound(tracks_.begin(), tracks_.end(), id,
                                     [](const TrackType& t, TrackId key) { return t.id() < key; });
    return it != tracks_.end() && it->id() == id ? &*it : nullptr;
  }

  /// Number of confirmed tracks: the world model's object count.
  std::size_t confirmed_count() const noexcept {
    std::size_t n = 0;
    for (const auto& track : tracks_) n += track.confirmed() ? 1 : 0;
    return n;
  }

  const TrackerConfig& config() const noexcept { return config_; }
  const Model& model() const noexcept { return model_; }
  /// Frames processed so far.
  std::int64_t frame() const noexcept { return frame_; }

 private:
  using Matrix3 = Eigen::Matrix<Scalar, 3, 3>;

  static Model model_from(const TrackerConfig& config) {
    Model model;
    detail::set_process_noise(model, static_cast<Scalar>(config.process_noise));
    return model;
  }

  void check_frame(const std::vector<DetectionType>& detections, Scalar stamp) const {
    if (!std::isfinite(stamp)) throw InvalidArgument("Tracker::step: stamp is not finite");
    if (frame_ > 0 && stamp < last_stamp_) {
      throw InvalidArgument("Tracker::step: stamp " + std::to_string(stamp) +
                            " is earlier than the previous frame's " + std::to_string(last_stamp_));
    }
    for (std::size_t j = 0; j < detections.size(); ++j) {
      const auto& d = detections[j];
      const std::string what = "detection " + std::to_string(j);
      validate(d.position, what.c_str());
      if (!std::isfinite(d.score) || !std::isfinite(d.box.x) || !std::isfinite(d.box.y) ||
          !std::isfinite(d.box.w) || !std::isfinite(d.box.h)) {
        throw InvalidArgument("Tracker::step: " + what + " has a non-finite score or box");
      }
    }
  }

  /// Candidate pairs of (track, detection) of the same label whose cost is within the widest gate.
  void collect_candidates(const std::vector<DetectionType>& detections) {
    const Scalar widest = static_cast<Scalar>(std::max(config_.gate, config_.recovery_gate));
    candidates_.clear();
    for (std::size_t i = 0; i < tracks_.size(); ++i) {
      const Gaussian<Scalar, 3> predicted = tracks_[i].position();
      const Eigen::LLT<Matrix3> llt(predicted.cov);
      if (llt.info() != Eigen::Success) {
        throw NumericalError("Tracker: track " + std::to_string(tracks_[i].id()) +
                             " lost positive definiteness");
      }
      for (std::size_t j = 0; j < detections.size(); ++j) {
        if (detections[j].label != tracks_[i].label()) continue;
        const Scalar c =
            detail::association_cost(config_.cost, predicted, llt, detections[j].position);
        if (c <= widest) candidates_.push_back({static_cast<int>(i), static_cast<int>(j), c});
      }
    }
  }

  /// Fills track_match_ / detection_match_ with the index of the partner, or -1.
  void associate(const std::vector<DetectionType>& detections) {
    collect_candidates(detections);
    track_match_.assign(tracks_.size(), -1);
    detection_match_.assign(detections.size(), -1);
    solve_pass(static_cast<Scalar>(config_.gate), config_.gate_policy);
    if (config_.recovery_gate > 0) {
      solve_pass(static_cast<Scalar>(config_.recovery_gate), GatePolicy::forbid);
    }
  }

  /// One gated assignment among the tracks and detections still unmatched.
  void solve_pass(Scalar gate, GatePolicy policy) {
    const int n_tracks = static_cast<int>(track_match_.size());
    const int n_detections = static_cast<int>(detection_match_.size());
    problem_.rows = n_tracks;
    problem_.cols = n_detections;
    problem_.entries.clear();
    const Scalar shift = policy == GatePolicy::unassigned_cost ? gate : Scalar(0);
    for (const auto& e : candidates_) {
      if (e.cost <= gate && track_match_[e.row] == -1 && detection_match_[e.col] == -1) {
        problem_.entries.push_back({e.row, e.col, static_cast<double>(e.cost - shift)});
      }
    }
    if (policy == GatePolicy::unassigned_cost) {
      // With every pair's cost shifted by -gate, leaving track i unmatched costs 0: a dummy
      // column of its own.
      problem_.cols += n_tracks;
      for (int i = 0; i < n_tracks; ++i) {
        if (track_match_[i] == -1) problem_.entries.push_back({i, n_detections + i, 0.0});
      }
    }
    const Assignment a = solve_assignment(problem_);
    for (std::size_t i = 0; i < track_match_.size(); ++i) {
      const int j = a.row_to_col[i];
      if (j >= 0 && static_cast<std::size_t>(j) < detection_match_.size()) {
        track_match_[i] = j;
        detection_match_[static_cast<std::size_t>(j)] = static_cast<int>(i);
      }
    }
  }

  void apply_associations(const std::vector<DetectionType>& detections, FrameResult& result) {
    result.detection_track.resize(detections.size());
    for (std::size_t i = 0; i < tracks_.size(); ++i) {
      const int j = track_match_[i];
      auto& track = tracks_[i];
      if (j < 0) {
        track.miss();
        continue;
      }
      track.associate(model_, detections[static_cast<std::size_t>(j)], frame_);
      if (config_.covariance_floor > 0) {
        track.floor_position_covariance(static_cast<Scalar>(config_.covariance_floor));
      }
      if (!track.confirmed() && track.consecutive_hits() > config_.n_init) track.confirm();
      result.detection_track[static_cast<std::size_t>(j)] = track.id();
    }
  }

  void remove_missed(FrameResult& result) {
    std::size_t kept = 0;
    for (std::size_t i = 0; i < tracks_.size(); ++i) {
      const auto& track = tracks_[i];
      const bool missed = track_match_[i] < 0;
      const bool expired =
          !track.confirmed() || (config_.max_misses && track.misses() > *config_.max_misses);
      if (missed && expired) {
        result.removals.push_back(track.id());
        continue;
      }
      if (kept != i) tracks_[kept] = tracks_[i];
      ++kept;
    }
    tracks_.erase(tracks_.begin() + static_cast<std::ptrdiff_t>(kept), tracks_.end());
  }

  void start_tracks(const std::vector<DetectionType>& detections, FrameResult& result) {
    const TrackStatus status =
        config_.n_init == 0 ? TrackStatus::confirmed : TrackStatus::tentative;
    for (std::size_t j = 0; j < detections.size(); ++j) {
      if (detection_match_[j] != -1) continue;
      tracks_.emplace_back(next_id_, model_, detections[j], frame_, status);
      if (config_.covariance_floor > 0) {
        tracks_.back().floor_position_covariance(static_cast<Scalar>(config_.covariance_floor));
      }
      result.detection_track[j] = next_id_;
      result.births.push_back(next_id_);
      ++next_id_;
    }
  }

  struct Candidate {
    int row;  ///< track index
    int col;  ///< detection index
    Scalar cost;
  };

  TrackerConfig config_;
  Model model_;
  std::vector<TrackType> tracks_;
  TrackId next_id_ = 1;
  std::int64_t frame_ = 0;
  Scalar last_stamp_ = 0;

  // Per-step scratch, kept to reuse its storage.
  std::vector<Candidate> candidates_;
  std::vector<int> track_match_;
  std::vector<int> detection_match_;
  SparseCost problem_;
};

/// Tracker of static objects (fruit) in double precision: the paper's world model.
using Tracker3d = Tracker<double, ConstantPosition<double, 3>>;
/// Tracker of moving objects with a constant-velocity model.
using TrackerCv3d = Tracker<double, ConstantVelocity<double, 3>>;

}  // namespace agrimot
