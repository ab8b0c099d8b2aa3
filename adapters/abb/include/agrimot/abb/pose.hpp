#pragma once
/// \file
/// Rigid poses as ABB controllers write them: a position in millimetres and a unit quaternion
/// q1 q2 q3 q4 with the scalar first (RAPID's orient), turned into Eigen::Isometry3d in metres.

#include <cmath>
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "agrimot/core/error.hpp"

namespace agrimot::abb {

/// A quaternion whose norm is off 1 by more than this is a wrong value, not rounding; one within
/// it is normalised.
inline constexpr double quaternion_norm_tolerance = 1e-3;

/// Metres per millimetre.
inline constexpr double metre_per_millimetre = 0.001;

namespace detail {

/// Why (w, x, y, z) is no orientation, or "" when it is one.
inline std::string quaternion_problem(double w, double x, double y, double z) {
  if (!std::isfinite(w) || !std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) {
    return "the quaternion is not finite";
  }
  const double norm = std::sqrt(w * w + x * x + y * y + z * z);
  if (std::abs(norm - 1) > quaternion_norm_tolerance) {
    return "the quaternion's norm is " + std::to_string(norm) + ", not 1 (tolerance " +
           std::to_string(quaternion_norm_tolerance) + ")";
  }
  return "";
}

}  // namespace detail

/// The pose at `translation_m` (metres) with orientation (w, x, y, z), normalised. Throws
/// InvalidArgument when a value is not finite or |‖q‖ − 1| > quaternion_norm_tolerance.
inline Eigen::Isometry3d pose_from_quaternion(const Eigen::Vector3d& translation_m, double w,
                                              double x, double y, double z) {
  if (!translation_m.allFinite()) throw InvalidArgument("pose: the translation is not finite");
  const std::string problem = detail::quaternion_problem(w, x, y, z);
  if (!problem.empty()) throw InvalidArgument("pose: " + problem);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::Quaterniond(w, x, y, z).normalized().toRotationMatrix();
  pose.translation() = translation_m;
  return pose;
}

/// The pose an ABB controller reports as [x, y, z] in mm and [q1, q2, q3, q4] (q1 the scalar).
inline Eigen::Isometry3d pose_from_abb(const Eigen::Vector3d& position_mm,
                                       const Eigen::Vector4d& q1234) {
  return pose_from_quaternion(position_mm * metre_per_millimetre, q1234[0], q1234[1], q1234[2],
                              q1234[3]);
}

/// Throws InvalidArgument unless `T` is finite and its linear part a rotation (orthonormal to
/// `tolerance`, determinant +1).
inline void require_rigid(const Eigen::Isometry3d& T, const char* what, double tolerance = 1e-6) {
  const auto fail = [&](const std::string& problem) {
    throw InvalidArgument(std::string(what) + ": " + problem);
  };
  if (!T.matrix().allFinite()) fail("is not finite");
  const Eigen::Matrix3d R = T.linear();
  if ((R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > tolerance ||
      R.determinant() < 0) {
    fail("the linear part is not a rotation");
  }
}

}  // namespace agrimot::abb
