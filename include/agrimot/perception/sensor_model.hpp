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

/// Covariance with standard deviation `sigma_along` along `direction` (any non-zero length) and
/// `sigma_across` in the plane perpendicular to it: σ∥² u uᵀ + σ⊥² (I − u uᵀ), u =
/// direction/|direction|.
inline Eigen::Matrix3d ray_covariance(const Eigen::Vector3d& direction, double sigma_along,
                                      double sigma_across) {
  const double norm = direction.norm();
  if (!(norm > 0) || !std::isfinite(norm)) {
    throw InvalidArgument("ray_covariance: direction must be finite and non-zero");
  }
  const Eigen::Vector3d u = direction / norm;
  const Eigen::Matrix3d along = u * u.transpose();
  return sigma_along * sigma_along * along +
         sigma_across * sigma_across * (Eigen::Matrix3d::Identity() - along);
}

/// Noise of one measured position at range d (distance from the camera centre, metres):
///   σ_range(d)   = range_sigma_offset + range_sigma_slope · d     (along the view ray)
///   σ_lateral(d) = lateral_sigma_slope · d                         (across it)
/// plus an isotropic extrinsic_sigma for the camera pose (hand–eye calibration, robot).
/// The defaults are the L515 model of docs/perception.md.
struct DepthNoiseModel {
  /// Linear fit through Intel's L515 depth accuracy figures, ~5 mm at 1 m and ~14 mm at 9 m.
  double range_sigma_offset = 0.003875;
  double range_sigma_slope = 0.001125;
  /// 2 mrad: about 1.5 pixels of a 960-pixel, 70° image (mask edge and registration error).
  double lateral_sigma_slope = 0.002;
  /// Camera pose error, assumed 2 mm.
  double extrinsic_sigma = 0.002;

  /// The L515 model (the defaults).
  static DepthNoiseModel l515() { return DepthNoiseModel{}; }

  double range_sigma(double range) const noexcept {
    return range_sigma_offset + range_sigma_slope * range;
  }
  double lateral_sigma(double range) const noexcept { return lateral_sigma_slope * range; }

  /// Covariance (camera frame, m²) of a position measured at `p_cam`.
  Eigen::Matrix3d covariance(const Eigen::Vector3d& p_cam) const {
    const double d = p_cam.norm();
    return ray_covariance(p_cam, range_sigma(d), lateral_sigma(d)) +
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
