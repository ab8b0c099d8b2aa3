#pragma once
/// \file
/// One object of the world model (paper §2.4): a Gaussian state kept by a Kalman filter plus the
/// attributes of its last associated detection and its lifecycle counters.

#include <cstdint>

#include <Eigen/Eigenvalues>

#include "agrimot/core/box.hpp"
#include "agrimot/core/gaussian.hpp"
#include "agrimot/filter/kalman.hpp"
#include "agrimot/track/detection.hpp"

namespace agrimot {

/// Stable identity of a track: positive, increasing in order of birth, never reused.
using TrackId = std::uint64_t;

/// Lifecycle stage (paper §2.4.2): a track is tentative until it has been associated on n_init
/// consecutive frames after its birth; only confirmed tracks belong to the reported world model.
enum class TrackStatus : std::uint8_t { tentative, confirmed };

/// A tracked object. The motion model's state must hold the 3D position in its first three
/// components (true of ConstantPosition and ConstantVelocity).
template <class Scalar, class Model>
class Track {
 public:
  using State = Gaussian<Scalar, Model::state_dim>;

  /// A new track from an unassociated detection: the state starts from the detection's Gaussian.
  Track(TrackId id, const Model& model, const Detection<Scalar>& detection, std::int64_t frame,
        TrackStatus status)
      : id_(id),
        status_(status),
        x_(model.initial_state(detection.position)),
        label_(detection.label),
        box_(detection.box),
        score_(detection.score),
        last_frame_(frame) {}

  TrackId id() const noexcept { return id_; }
  TrackStatus status() const noexcept { return status_; }
  bool confirmed() const noexcept { return status_ == TrackStatus::confirmed; }

  /// The full filter state (position first).
  const State& state() const noexcept { return x_; }
  /// Position mean and covariance in the world frame.
  Gaussian<Scalar, 3> position() const {
    return {x_.mean.template head<3>(), x_.cov.template topLeftCorner<3, 3>()};
  }

  /// Class and image box of the last associated detection (replaced on every association).
  int label() const noexcept { return label_; }
  const Box<Scalar>& box() const noexcept { return box_; }
  Scalar score() const noexcept { return score_; }

  /// Frames with an associated detection, birth included.
  int hits() const noexcept { return hits_; }
  /// Associations in an unbroken run ending at the last frame seen.
  int consecutive_hits() const noexcept { return consecutive_hits_; }
  /// Frames missed since the last association.
  int misses() const noexcept { return misses_; }
  /// Frames since birth (0 on the frame of birth).
  int age() const noexcept { return age_; }
  /// The tracker's frame counter at the last association.
  std::int64_t last_frame() const noexcept { return last_frame_; }

  /// Moves the state one step forward in time.
  void predict(const Model& model, Scalar dt) {
    agrimot::predict(model, x_, dt);
    ++age_;
  }

  /// Fuses an associated detection and takes over its class, box and score.
  void associate(const Model& model, const Detection<Scalar>& detection, std::int64_t frame) {
    agrimot::update(model, x_, detection.position);
    label_ = detection.label;
    box_ = detection.box;
    score_ = detection.score;
    ++hits_;
    ++consecutive_hits_;
    misses_ = 0;
    last_frame_ = frame;
  }

  /// Records a frame without an associated detection.
  void miss() noexcept {
    consecutive_hits_ = 0;
    ++misses_;
  }

  void confirm() noexcept { status_ = TrackStatus::confirmed; }

  /// Raises the position covariance's eigenvalues to at least `min_variance`, so that a static
  /// object observed many times cannot become more certain than the sensor justifies.
  void floor_position_covariance(Scalar min_variance) {
    using Matrix3 = Eigen::Matrix<Scalar, 3, 3>;
    Eigen::SelfAdjointEigenSolver<Matrix3> eig;
    eig.computeDirect(x_.cov.template topLeftCorner<3, 3>());
    const auto lambda = eig.eigenvalues();
    if (lambda.minCoeff() >= min_variance) return;
    const Matrix3 floored = eig.eigenvectors() * lambda.cwiseMax(min_variance).asDiagonal() *
                            eig.eigenvectors().transpose();
    x_.cov.template topLeftCorner<3, 3>() = Scalar(0.5) * (floored + floored.transpose());
  }

 private:
  TrackId id_;
  TrackStatus status_;
  State x_;
  int label_;
  Box<Scalar> box_;
  Scalar score_;
  int hits_ = 1;
  int consecutive_hits_ = 1;
  int misses_ = 0;
  int age_ = 0;
  std::int64_t last_frame_;
};

}  // namespace agrimot
