#pragma once
// The tracker exactly as the paper describes a frame (§2.4), written for clarity alone: every
// track predicted on every frame, every (track, detection) pair costed, one SparseCost over all
// tracks handed to solve_assignment, counters kept per track. Tests compare Tracker with it.

#include <agrimot/assign/solve_assignment.hpp>
#include <agrimot/filter/kalman.hpp>
#include <agrimot/track/cost_model.hpp>
#include <agrimot/track/detection.hpp>
#include <agrimot/track/track.hpp>
#include <agrimot/track/tracker_config.hpp>

#include <algorithm>
#include <vector>

namespace agrimot::test {

template <class Model>
class ReferenceTracker {
 public:
  struct Track {
    TrackId id;
    TrackStatus status;
    Gaussian<double, Model::state_dim> x;
    int label;
    Boxd box;
    double score;
    int hits = 1;
    int consecutive_hits = 1;
    int misses = 0;
    int age = 0;
    std::int64_t last_frame;
  };

  struct Result {
    std::vector<TrackId> detection_track, births, removals;
  };

  ReferenceTracker(const TrackerConfig& config, const Model& model)
      : config_(config), model_(model) {}

  Result step(const std::vector<Detection3d>& detections, double stamp) {
    if (frame_ > 0) {
      for (auto& t : tracks_) {
        predict(model_, t.x, stamp - last_stamp_);
        ++t.age;
      }
    }
    last_stamp_ = stamp;
    ++frame_;

    // Costs of all same-label pairs within the widest gate.
    struct Candidate {
      int row, col;
      double cost;
    };
    std::vector<Candidate> candidates;
    const double widest = std::max(config_.gate, config_.recovery_gate);
    for (std::size_t i = 0; i < tracks_.size(); ++i) {
      const Gaussian3d p{tracks_[i].x.mean.template head<3>(),
                         tracks_[i].x.cov.template topLeftCorner<3, 3>()};
      const SmallCholesky<double, 3> llt(p.cov);
      for (std::size_t j = 0; j < detections.size(); ++j) {
        if (detections[j].label != tracks_[i].label) continue;
        const double c = detail::association_cost(config_.cost, p, llt, detections[j].position);
        if (c <= widest) candidates.push_back({static_cast<int>(i), static_cast<int>(j), c});
      }
    }

    std::vector<int> track_match(tracks_.size(), -1), detection_match(detections.size(), -1);
    const auto pass = [&](double gate, GatePolicy policy) {
      SparseCost problem;
      problem.rows = static_cast<int>(tracks_.size());
      problem.cols = static_cast<int>(detections.size());
      const double shift = policy == GatePolicy::unassigned_cost ? gate : 0.0;
      for (const auto& e : candidates) {
        if (e.cost <= gate && track_match[e.row] == -1 && detection_match[e.col] == -1) {
          problem.entries.push_back({e.row, e.col, e.cost - shift});
        }
      }
      if (policy == GatePolicy::unassigned_cost) {
        for (int i = 0; i < problem.rows; ++i) {
          if (track_match[i] == -1) problem.entries.push_back({i, problem.cols + i, 0.0});
        }
        problem.cols += problem.rows;
      }
      const Assignment a = solve_assignment(problem);
      for (std::size_t i = 0; i < tracks_.size(); ++i) {
        const int j = a.row_to_col[i];
        if (j >= 0 && j < static_cast<int>(detections.size())) {
          track_match[i] = j;
          detection_match[j] = static_cast<int>(i);
        }
      }
    };
    pass(config_.gate, config_.gate_policy);
    if (config_.recovery_gate > 0) pass(config_.recovery_gate, GatePolicy::forbid);

    Result result;
    result.detection_track.resize(detections.size());
    std::vector<Track> kept;
    for (std::size_t i = 0; i < tracks_.size(); ++i) {
      Track& t = tracks_[i];
      const int j = track_match[i];
      if (j >= 0) {
        const Detection3d& d = detections[j];
        update(model_, t.x, d.position);
        t.label = d.label;
        t.box = d.box;
        t.score = d.score;
        ++t.hits;
        ++t.consecutive_hits;
        t.misses = 0;
        t.last_frame = frame_;
        floor(t);
        if (t.status == TrackStatus::tentative && t.consecutive_hits > config_.n_init) {
          t.status = TrackStatus::confirmed;
        }
        result.detection_track[j] = t.id;
      } else {
        t.consecutive_hits = 0;
        ++t.misses;
        const bool expired = t.status == TrackStatus::tentative ||
                             (config_.max_misses && t.misses > *config_.max_misses);
        if (expired) {
          result.removals.push_back(t.id);
          continue;
        }
      }
      kept.push_back(t);
    }
    tracks_ = kept;
    for (std::size_t j = 0; j < detections.size(); ++j) {
      if (detection_match[j] != -1) continue;
      const Detection3d& d = detections[j];
      Track t{next_id_,
              config_.n_init == 0 ? TrackStatus::confirmed : TrackStatus::tentative,
              model_.initial_state(d.position),
              d.label,
              d.box,
              d.score,
              1,
              1,
              0,
              0,
              frame_};
      floor(t);
      tracks_.push_back(t);
      result.detection_track[j] = next_id_;
      result.births.push_back(next_id_++);
    }
    return result;
  }

  const std::vector<Track>& tracks() const { return tracks_; }

 private:
  void floor(Track& t) const {
    if (config_.covariance_floor <= 0) return;
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
    eig.computeDirect(t.x.cov.template topLeftCorner<3, 3>());
    const Eigen::Vector3d lambda = eig.eigenvalues();
    if (lambda.minCoeff() >= config_.covariance_floor) return;
    const Eigen::Matrix3d floored = eig.eigenvectors() *
                                    lambda.cwiseMax(config_.covariance_floor).asDiagonal() *
                                    eig.eigenvectors().transpose();
    t.x.cov.template topLeftCorner<3, 3>() = 0.5 * (floored + floored.transpose());
  }

  TrackerConfig config_;
  Model model_;
  std::vector<Track> tracks_;
  TrackId next_id_ = 1;
  std::int64_t frame_ = 0;
  double last_stamp_ = 0;
};

}  // namespace agrimot::test
