#pragma once
/// \file
/// Constant-velocity motion model (white-noise acceleration): for objects that drift in the world
/// frame, e.g. through odometry error or a swaying plant.

#include <Eigen/Core>

#include "agrimot/core/gaussian.hpp"
#include "agrimot/core/validation.hpp"

namespace agrimot {

/// State [p; v] in 2N dimensions, p' = p + v dt, driven by white acceleration of spectral density
/// acceleration_psd; the position is measured. A policy type for predict() and update()
/// (filter/kalman.hpp). The two defaults are generic starting values, not from the paper (which
/// uses ConstantPosition): tune them to the motion at hand.
template <class Scalar, int N>
struct ConstantVelocity {
  using ScalarType = Scalar;
  static constexpr int state_dim = 2 * N;
  static constexpr int measurement_dim = N;
  using StateVector = Eigen::Matrix<Scalar, state_dim, 1>;
  using StateMatrix = Eigen::Matrix<Scalar, state_dim, state_dim>;
  using MeasurementMatrix = Eigen::Matrix<Scalar, measurement_dim, state_dim>;

  /// Spectral density of the white acceleration per axis (m²/s³); finite and ≥ 0.
  Scalar acceleration_psd = Scalar(1e-2);
  /// Variance of each velocity component of a new track (m²/s²); finite and ≥ 0.
  Scalar initial_velocity_var = Scalar(1e-2);

  /// Sets acceleration_psd: what TrackerConfig::process_noise means for this model (validated by
  /// Q()).
  void set_process_noise(Scalar psd) noexcept { acceleration_psd = psd; }

  /// [I dt I; 0 I]. Throws InvalidArgument for a negative or non-finite dt.
  StateMatrix F(Scalar dt) const {
    require_non_negative(dt, "ConstantVelocity: dt");
    StateMatrix f = StateMatrix::Identity();
    f.template topRightCorner<N, N>().diagonal().setConstant(dt);
    return f;
  }

  /// acceleration_psd · [dt³/3 I, dt²/2 I; dt²/2 I, dt I]. With ẋ = A x + G w, A = [0 I; 0 0],
  /// G = [0; I] and E[w(t) w(s)ᵀ] = psd I δ(t − s), the noise gathered over one step is
  /// ∫₀^dt e^{Aτ} G psd Gᵀ e^{Aᵀτ} dτ; since e^{Aτ} G = [τ I; I] the integrand is
  /// psd [τ² I, τ I; τ I, I], whose integral is the matrix above. Throws InvalidArgument for a
  /// negative or non-finite dt or acceleration_psd.
  StateMatrix Q(Scalar dt) const {
    require_non_negative(dt, "ConstantVelocity: dt");
    require_non_negative(acceleration_psd, "ConstantVelocity: acceleration_psd");
    const Scalar dt2 = dt * dt;
    StateMatrix q = StateMatrix::Zero();
    q.template topLeftCorner<N, N>().diagonal().setConstant(acceleration_psd * dt2 * dt / 3);
    q.template topRightCorner<N, N>().diagonal().setConstant(acceleration_psd * dt2 / 2);
    q.template bottomLeftCorner<N, N>().diagonal().setConstant(acceleration_psd * dt2 / 2);
    q.template bottomRightCorner<N, N>().diagonal().setConstant(acceleration_psd * dt);
    return q;
  }

  /// [I 0]: the position is measured.
  MeasurementMatrix H() const {
    MeasurementMatrix h = MeasurementMatrix::Zero();
    h.template leftCols<N>().setIdentity();
    return h;
  }

  /// Position from the measurement (mean z.mean, covariance z.cov), velocity 0 with variance
  /// initial_velocity_var per axis, uncorrelated. Throws InvalidArgument for a negative or
  /// non-finite initial_velocity_var.
  Gaussian<Scalar, state_dim> initial_state(const Gaussian<Scalar, measurement_dim>& z) const {
    require_non_negative(initial_velocity_var, "ConstantVelocity: initial_velocity_var");
    Gaussian<Scalar, state_dim> x;
    x.mean.template head<N>() = z.mean;
    x.cov.template topLeftCorner<N, N>() = z.cov;
    x.cov.template bottomRightCorner<N, N>().diagonal().setConstant(initial_velocity_var);
    return x;
  }
};

using ConstantVelocity3d = ConstantVelocity<double, 3>;
using ConstantVelocity3f = ConstantVelocity<float, 3>;

}  // namespace agrimot
