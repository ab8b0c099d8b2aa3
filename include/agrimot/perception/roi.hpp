#pragma once
/// \file
/// The region of interest of the paper's eq. (1): an axis-aligned box in the robot frame that
/// keeps the fruit of the plant in front of the robot and drops those of neighbouring plants.

#include <cmath>
#include <limits>

#include <Eigen/Core>

#include "agrimot/core/error.hpp"

namespace agrimot {

/// Axis-aligned box lower ≤ p ≤ upper (inclusive, per axis); an unbounded side is ±infinity.
template <class Scalar>
struct Roi {
  using Vector = Eigen::Matrix<Scalar, 3, 1>;

  Vector lower = Vector::Constant(-std::numeric_limits<Scalar>::infinity());
  Vector upper = Vector::Constant(std::numeric_limits<Scalar>::infinity());

  /// Eq. (1) of the paper, metres: −0.2 ≤ x ≤ 0.2 (along the row), −0.8 ≤ y (across it),
  /// 0.4 ≤ z (height).
  static Roi paper() {
    constexpr Scalar inf = std::numeric_limits<Scalar>::infinity();
    Roi roi;
    roi.lower = Vector(Scalar(-0.2), Scalar(-0.8), Scalar(0.4));
    roi.upper = Vector(Scalar(0.2), inf, inf);
    return roi;
  }

  /// Whether p lies inside, bounds included; a point with a NaN coordinate does not.
  bool contains(const Vector& p) const noexcept {
    return (p.array() >= lower.array()).all() && (p.array() <= upper.array()).all();
  }

  /// Throws InvalidArgument when a bound is NaN or lower > upper on some axis.
  void check() const {
    for (int i = 0; i < 3; ++i) {
      if (std::isnan(lower(i)) || std::isnan(upper(i)) || lower(i) > upper(i)) {
        throw InvalidArgument("Roi: need lower <= upper on every axis, no NaN bounds");
      }
    }
  }
};

using Roid = Roi<double>;
using Roif = Roi<float>;

}  // namespace agrimot
