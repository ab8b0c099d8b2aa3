#pragma once
/// \file
/// Measurement noise of a time-of-flight depth camera (Intel RealSense L515 class) at a point of
/// the camera frame: range noise along the view ray, lateral noise across it. The values and
/// their sources are in docs/perception.md.

#include <cmath>
#include <initializer_list>
#include <string>

#include <Eigen/Core>

#include "agrimot/core/error.hpp"

namespace agrimot {

/// Covariance with standard deviation `sigma_along` along `direction` (a 3-vector of any
/// non-zero length, or an expression of one) and `sigma_across` in the plane perpendicular to it:
/// σ∥² u uᵀ + σ⊥² (I − u uᵀ), u = direction/|direction|. Computed in the direction's scalar.
template <class Derived>
Eigen::Matrix<typename Derived::Scalar, 3, 3> ray_covariance(
    const Eigen::MatrixBase<Derived>& direction, typename Derived::Scalar sigma_along,
    typename Derived::Scalar sigma_across) {
  EIGEN_STATIC_ASSERT_VECTOR_SPECIFIC_SIZE(Derived, 3)
  using Scalar = typename Derived::Scalar;
  using Matrix3 = Eigen::Matrix<Scalar, 3, 3>;
  const Scalar norm = direction.norm();
  if (!(norm > 0) || !std::isfinite(norm)) {
    throw InvalidArgument("ray_covariance: direction must be finite and non-zero");
  }
  const Eigen::Matrix<Scalar, 3, 1> u = direction / norm;
  const Matrix3 along = u * u.transpose();
  return sigma_along * sigma_along * along +
         sigma_across * sigma_across * (Matrix3::Identity() - along);
}

/// Noise of one measured position at range d (distance from the camera centre, metres):
///   σ_range(d)   = range_sigma_offset + range_sigma_slope · d     (along the view ray)
///   σ_lateral(d) = lateral_sigma_slope · d                         (across it)
/// plus an isotropic extrinsic_sigma for the camera pose (hand–eye calibration, robot).
/// The defaults are the L515 model of docs/perception.md.
struct DepthNoiseModel {
  /// Linear fit through Intel's L515 depth accuracy figures, ~5 mm at 1 m and ~14 mm at 9 m.
  double range_sigma_offset = 0.003875;
  /// Growth of σ_range with the range (metres per metre).
  double range_sigma_slope = 0.001125;
  /// 2 mrad: about 1.5 pixels of a 960-pixel, 70° image (mask edge and registration error).
  double lateral_sigma_slope = 0.002;
  /// Camera pose error, assumed 2 mm.
  double extrinsic_sigma = 0.002;

  /// The L515 model (the defaults).
  static DepthNoiseModel l515() { return DepthNoiseModel{}; }

  /// σ_range at range d (metres).
  double range_sigma(double range) const noexcept {
    return range_sigma_offset + range_sigma_slope * range;
  }
  /// σ_lateral at range d (metres).
  double lateral_sigma(double range) const noexcept { return lateral_sigma_slope * range; }

  /// Covariance (camera frame, m²) of a position measured at `p_cam` (a double 3-vector, or an
  /// expression of one).
  template <class Derived>
  Eigen::Matrix3d covariance(const Eigen::MatrixBase<Derived>& p_cam) const {
    const Eigen::Vector3d p = p_cam;
    const double d = p.norm();
    return ray_covariance(p, range_sigma(d), lateral_sigma(d)) +
           extrinsic_sigma * extrinsic_sigma * Eigen::Matrix3d::Identity();
  }

  /// Throws InvalidArgument unless every parameter is finite and >= 0.
  void check() const {
    for (double v : {range_sigma_offset, range_sigma_slope, lateral_sigma_slope, extrinsic_sigma}) {
      if (!std::isfinite(v) || v < 0) {
        throw InvalidArgument("DepthNoiseModel: parameters must be finite and >= 0, got " +
                              std::to_string(v));
      }
    }
  }
};

}  // namespace agrimot
