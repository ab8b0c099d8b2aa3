#pragma once
/// \file
/// One object of the world model (paper §2.4): a Gaussian state kept by a Kalman filter plus the
/// attributes of its last associated detection and its lifecycle counters.

#include <cstdint>

#include <Eigen/Eigenvalues>

#include "agrimot/core/box.hpp"
#include "agrimot/core/gaussian.hpp"
#include "agrimot/core/small_cholesky.hpp"
#include "agrimot/filter/kalman.hpp"
#include "agrimot/track/detail/deferred_prediction.hpp"
#include "agrimot/track/detection.hpp"
#include "agrimot/track/track_id.hpp"

namespace agrimot {

/// Lifecycle stage (paper §2.4.2): a track is tentative until it has been associated on n_init
/// consecutive frames after its birth; only confirmed tracks belong to the reported world model.
enum class TrackStatus : std::uint8_t { tentative, confirmed };

template <class Model>
class Tracker;

/// A tracked object. The motion model's state must hold the 3D position in its first three
/// components (true of ConstantPosition and ConstantVelocity).
///
/// The lifecycle counters are kept as frame numbers (birth, last association, and `now`, the frame
/// the state has been predicted to), so a track that nobody looks at needs no work per frame; the
/// tracker brings a track up to date before it hands it out.
template <class Model>
class Track {
 public:
  /// The scalar of the motion model's state, float or double.
  using Scalar = typename Model::ScalarType;
  /// The filter state: a Gaussian over the model's state.
  using State = Gaussian<Scalar, Model::state_dim>;

  /// A new track from an unassociated detection: the state starts from the detection's Gaussian.
  Track(TrackId id, const Model& model, const Detection<Scalar>& detection, std::int64_t frame,
        TrackStatus status)
      : id_(id),
        x_(model.initial_state(detection.position)),
        box_(detection.box),
        score_(detection.score),
        birth_frame_(frame),
        last_frame_(frame),
        now_(frame),
        label_(detection.label),
        status_(status) {}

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
  int consecutive_hits() const noexcept { return last_frame_ == now_ ? run_ : 0; }
  /// Frames missed since the last association.
  int misses() const noexcept { return static_cast<int>(now_ - last_frame_); }
  /// Frames since birth (0 on the frame of birth).
  int age() const noexcept { return static_cast<int>(now_ - birth_frame_); }
  /// The tracker's frame counter at the last association.
  std::int64_t last_frame() const noexcept { return last_frame_; }

 private:
  friend class Tracker<Model>;

  /// Moves the state one frame forward in time.
  void predict(const Model& model, Scalar dt) {
    agrimot::predict(model, x_, dt);
    ++now_;
  }

  /// Moves the state forward to `frame` in one go (models with DeferredPrediction only): the same
  /// numbers as one predict() per frame.
  void catch_up(const Model& model, std::int64_t frame) noexcept {
    if (frame <= now_) return;
    detail::DeferredPrediction<Model>::apply(model, x_, frame - now_);
    now_ = frame;
  }

  /// A track as recorded in a TrackerState (TrackRecord), its state predicted to `now`.
  template <class Record>
  Track(const Record& r, std::int64_t now)
      : id_(r.id),
        x_(r.state),
        box_(r.box),
        score_(r.score),
        birth_frame_(r.birth_frame),
        last_frame_(r.last_frame),
        now_(now),
        label_(r.label),
        hits_(r.hits),
        run_(r.run),
        status_(r.status) {}

  /// Fuses an associated detection (validated by the tracker) into the state, predicted to the
  /// frame of the detection. Throws NumericalError, changing nothing, when the innovation
  /// covariance is not positive definite.
  void update(const Model& model, const Detection<Scalar>& detection) {
    detail::update_finite(model, x_, detection.position);
  }

  /// Counts the association with a detection on `frame`, whose update() is done, and takes over
  /// its class, box and score.
  void associated(const Detection<Scalar>& detection, std::int64_t frame) noexcept {
    label_ = detection.label;
    box_ = detection.box;
    score_ = detection.score;
    ++hits_;
    run_ = last_frame_ == frame - 1 ? run_ + 1 : 1;
    last_frame_ = frame;
  }

  void confirm() noexcept { status_ = TrackStatus::confirmed; }

  /// Raises the position covariance's eigenvalues to at least `min_variance`, so that a static
  /// object observed many times cannot become more certain than the sensor justifies.
  void floor_position_covariance(Scalar min_variance) {
    using Matrix3 = Eigen::Matrix<Scalar, 3, 3>;
    auto P = x_.cov.template topLeftCorner<3, 3>();
    // The two common cases need no eigendecomposition (whose closed form takes a cosine, a sine
    // and an arc tangent), only a factorisation: every eigenvalue above the floor (P - floor I
    // positive definite) leaves P as it is, and every eigenvalue below it (floor I - P positive
    // definite), as for a fruit seen many times, makes P the floor times I, exactly.
    const Matrix3 floor = min_variance * Matrix3::Identity();
    if (SmallCholesky<Scalar, 3>(Matrix3(P - floor)).ok()) return;
    if (SmallCholesky<Scalar, 3>(Matrix3(floor - P)).ok()) {
      P = floor;
      return;
    }
    Eigen::SelfAdjointEigenSolver<Matrix3> eig;
    eig.computeDirect(P);
    const auto lambda = eig.eigenvalues();
    if (lambda.minCoeff() >= min_variance) return;
    const Matrix3 floored = eig.eigenvectors() * lambda.cwiseMax(min_variance).asDiagonal() *
                            eig.eigenvectors().transpose();
    P = Scalar(0.5) * (floored + floored.transpose());
  }

  TrackId id_;
  State x_;
  Box<Scalar> box_;
  Scalar score_;
  std::int64_t birth_frame_;
  std::int64_t last_frame_;
  std::int64_t now_;
  int label_;
  int hits_ = 1;
  int run_ = 1;  ///< length of the run of associations ending at last_frame_
  TrackStatus status_;
};

}  // namespace agrimot
