#pragma once
/// \file
/// Constant-position motion model, the paper's model for fruit that do not move (§2.4.3): the state
/// is the position, and a prediction only widens its uncertainty.

#include <Eigen/Core>

#include "agrimot/core/gaussian.hpp"
#include "agrimot/core/validation.hpp"

namespace agrimot {

/// Static objects in N dimensions: x' = x + w with w ~ N(0, q I) per step, and the measurement is
/// the position itself. A policy type for predict() and update() (filter/kalman.hpp).
template <class Scalar, int N>
struct ConstantPosition {
  using ScalarType = Scalar;
  static constexpr int state_dim = N;
  static constexpr int measurement_dim = N;
  using StateVector = Eigen::Matrix<Scalar, state_dim, 1>;
  using StateMatrix = Eigen::Matrix<Scalar, state_dim, state_dim>;
  using MeasurementMatrix = Eigen::Matrix<Scalar, measurement_dim, state_dim>;

  /// Process noise variance added per step (m²); finite and ≥ 0. The paper's authors' public
  /// tracker uses 1e-3.
  Scalar q = Scalar(1e-3);

  /// Sets q: what TrackerConfig::process_noise means for this model (validated by Q()).
  void set_process_noise(Scalar variance_per_step) noexcept { q = variance_per_step; }

  /// Identity: the objects do not move. dt is not used but must be finite and ≥ 0
  /// (InvalidArgument otherwise), like for every model.
  StateMatrix F(Scalar dt) const {
    require_non_negative(dt, "ConstantPosition: dt");
    return StateMatrix::Identity();
  }

  /// q I per step, whatever dt (finite, ≥ 0). Throws InvalidArgument for a negative or non-finite
  /// dt or q.
  StateMatrix Q(Scalar dt) const {
    require_non_negative(dt, "ConstantPosition: dt");
    require_non_negative(q, "ConstantPosition: q");
    return q * StateMatrix::Identity();
  }

  /// Identity: the position is measured directly.
  MeasurementMatrix H() const { return MeasurementMatrix::Identity(); }
  /// H = I, which lets update() leave out the products with it.
  static constexpr bool identity_measurement = true;

  /// The state a first measurement gives: x = z.mean, P = z.cov (= R).
  Gaussian<Scalar, state_dim> initial_state(const Gaussian<Scalar, measurement_dim>& z) const {
    return {z.mean, z.cov};
  }
};

using ConstantPosition3d = ConstantPosition<double, 3>;
using ConstantPosition3f = ConstantPosition<float, 3>;

}  // namespace agrimot
