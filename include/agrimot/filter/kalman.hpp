#pragma once
/// \file
/// Kalman filter predict and update for any motion model policy (filter/constant_position.hpp,
/// filter/constant_velocity.hpp): a type with ScalarType, state_dim, measurement_dim, F(dt), Q(dt)
/// and H(). The state is a Gaussian (x = mean, P = cov); a measurement z carries R as its cov.

#include <type_traits>

#include <Eigen/Core>

#include "agrimot/core/error.hpp"
#include "agrimot/core/gaussian.hpp"
#include "agrimot/core/small_cholesky.hpp"
#include "agrimot/core/symmetrize.hpp"
#include "agrimot/core/validation.hpp"

namespace agrimot {
/// Propagates the state over dt: x = F x, P = F P Fᵀ + Q, P made exactly symmetric. Throws
/// InvalidArgument for a non-finite entry in x, or (from the model) a negative or non-finite dt or
/// noise parameter.
template <class Model>
void predict(const Model& m, Gaussian<typename Model::ScalarType, Model::state_dim>& x,
             typename Model::ScalarType dt) {
  require_finite(x.mean, "predict: state mean");
  require_finite(x.cov, "predict: state covariance");
  const typename Model::StateMatrix F = m.F(dt);
  x.mean = F * x.mean;
  x.cov = F * x.cov * F.transpose() + m.Q(dt);
  symmetrize(x.cov);
}

/// The measurement the state predicts, without measurement noise: (H x, H P Hᵀ), the covariance
/// made exactly symmetric. Add R for the innovation covariance S. Throws InvalidArgument for a
/// non-finite entry in x.
template <class Model>
Gaussian<typename Model::ScalarType, Model::measurement_dim> predict_measurement(
    const Model& m, const Gaussian<typename Model::ScalarType, Model::state_dim>& x) {
  require_finite(x.mean, "predict_measurement: state mean");
  require_finite(x.cov, "predict_measurement: state covariance");
  const typename Model::MeasurementMatrix H = m.H();
  Gaussian<typename Model::ScalarType, Model::measurement_dim> z;
  z.mean = H * x.mean;
  z.cov = H * x.cov * H.transpose();
  symmetrize(z.cov);
  return z;
}

namespace detail {

/// Whether a model declares `identity_measurement = true`: H = I, the state is what is measured.
template <class Model, class = void>
struct IdentityMeasurement : std::false_type {};
template <class Model>
struct IdentityMeasurement<Model, std::void_t<decltype(Model::identity_measurement)>>
    : std::bool_constant<Model::identity_measurement> {};

/// The update of update_finite() when H = I, written out: S = P + R, Kᵀ = S⁻¹ Pᵀ, and the Joseph
/// form (I − K) P (I − K)ᵀ + K R Kᵀ computed on and below the diagonal only and mirrored, which
/// makes it exactly symmetric. The general form multiplies by H and I − K H in full, 3 × 3
/// products that cost several times this.
template <class Scalar, int n>
void update_identity(Gaussian<Scalar, n>& x, const Gaussian<Scalar, n>& z) {
  using Matrix = Eigen::Matrix<Scalar, n, n>;
  const Matrix& P = x.cov;
  const Matrix& R = z.cov;
  const SmallCholesky<Scalar, n> llt(Matrix(P + R));
  if (!llt.ok()) {
    throw NumericalError(
        "update: the innovation covariance S = H P H^T + R is not positive definite");
  }
  Matrix Kt = P.transpose();
  llt.solve_in_place(Kt);  // Kᵀ = S⁻¹ Pᵀ: K(i, j) = Kt(j, i)
  const Eigen::Matrix<Scalar, n, 1> innovation = z.mean - x.mean;
  Matrix A;   // I − K
  Matrix AP;  // (I − K) P
  Matrix KR;  // K R
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) A(i, j) = (i == j ? Scalar(1) : Scalar(0)) - Kt(j, i);
  }
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      Scalar ap = 0;
      Scalar kr = 0;
      for (int p = 0; p < n; ++p) {
        ap += A(i, p) * P(p, j);
        kr += Kt(p, i) * R(p, j);
      }
      AP(i, j) = ap;
      KR(i, j) = kr;
    }
  }
  Matrix updated;
  for (int j = 0; j < n; ++j) {
    for (int i = j; i < n; ++i) {
      Scalar v = 0;
      for (int p = 0; p < n; ++p) v += AP(i, p) * A(j, p) + KR(i, p) * Kt(p, j);
      updated(i, j) = v;
      updated(j, i) = v;
    }
  }
  for (int i = 0; i < n; ++i) {
    Scalar gain = 0;
    for (int p = 0; p < n; ++p) gain += Kt(p, i) * innovation(p);
    x.mean(i) += gain;
  }
  x.cov = updated;
}

/// update() without its checks of x and z, for callers that keep both finite (the tracker
/// validates every detection and its tracks' states stay finite). Throws NumericalError when S is
/// not positive definite.
template <class Model>
void update_finite(const Model& m, Gaussian<typename Model::ScalarType, Model::state_dim>& x,
                   const Gaussian<typename Model::ScalarType, Model::measurement_dim>& z) {
  using Scalar = typename Model::ScalarType;
  constexpr int n = Model::state_dim;
  constexpr int k = Model::measurement_dim;
  if constexpr (IdentityMeasurement<Model>::value) {
    static_assert(n == k, "identity_measurement needs as many measurements as states");
    update_identity(x, z);
  } else {
    const typename Model::MeasurementMatrix H = m.H();
    const Eigen::Matrix<Scalar, k, k>& R = z.cov;
    const Eigen::Matrix<Scalar, k, k> S = H * x.cov * H.transpose() + R;
    const SmallCholesky<Scalar, k> llt(S);
    if (!llt.ok()) {
      throw NumericalError(
          "update: the innovation covariance S = H P H^T + R is not positive definite");
    }
    // K = P Hᵀ S⁻¹, so Kᵀ = S⁻¹ H Pᵀ (S is symmetric).
    Eigen::Matrix<Scalar, k, n> Kt = H * x.cov.transpose();
    llt.solve_in_place(Kt);
    const Eigen::Matrix<Scalar, n, k> K = Kt.transpose();
    x.mean += K * (z.mean - H * x.mean);
    const Eigen::Matrix<Scalar, n, n> I_KH = Eigen::Matrix<Scalar, n, n>::Identity() - K * H;
    x.cov = I_KH * x.cov * I_KH.transpose() + K * R * K.transpose();
    symmetrize(x.cov);
  }
}

}  // namespace detail

/// Corrects the state with a measurement z (mean z, covariance R): S = H P Hᵀ + R,
/// K = P Hᵀ S⁻¹ (by Cholesky substitution, no explicit inverse), x = x + K (z − H x), and P in the
/// Joseph form (I − K H) P (I − K H)ᵀ + K R Kᵀ, which stays symmetric positive definite under
/// rounding where the short form (I − K H) P does not; P is then made exactly symmetric.
/// Preconditions: P and R symmetric (validate() checks detections). Throws InvalidArgument for a
/// non-finite entry in x or z, NumericalError when S or the updated P is not positive definite in
/// floating point (covariances so nearly singular that the update's rounding exceeds their
/// smallest eigenvalues); x is then unchanged. Otherwise the updated P is exactly symmetric and
/// has a Cholesky factor.
template <class Model>
void update(const Model& m, Gaussian<typename Model::ScalarType, Model::state_dim>& x,
            const Gaussian<typename Model::ScalarType, Model::measurement_dim>& z) {
  require_finite(x.mean, "update: state mean");
  require_finite(x.cov, "update: state covariance");
  require_finite(z.mean, "update: measurement mean");
  require_finite(z.cov, "update: measurement covariance");
  Gaussian<typename Model::ScalarType, Model::state_dim> updated = x;
  detail::update_finite(m, updated, z);
  if (!SmallCholesky<typename Model::ScalarType, Model::state_dim>(updated.cov).ok()) {
    throw NumericalError(
        "update: the updated covariance is not positive definite in floating "
        "point (the covariances are too nearly singular)");
  }
  x = updated;
}

}  // namespace agrimot
