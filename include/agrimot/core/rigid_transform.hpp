#pragma once
/// \file
/// Moving a Gaussian between coordinate frames, e.g. a detection from the camera frame into the
/// robot frame (paper, Algorithm 1): the mean and the covariance both change.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "agrimot/core/gaussian.hpp"
#include "agrimot/core/symmetrize.hpp"

namespace agrimot {

/// The distribution of T·X for X ~ g and T = (R, t): mean R μ + t, covariance R Σ Rᵀ, made exactly
/// symmetric. Written for rigid transforms (Eigen::Isometry3d), it is exact for any affine T, as
/// R is then the linear part. Values pass through unchecked (a NaN stays a NaN): validate() where
/// they enter.
template <class Scalar, int Dim, int Mode, int Options>
Gaussian<Scalar, Dim> transform(const Eigen::Transform<Scalar, Dim, Mode, Options>& T,
                                const Gaussian<Scalar, Dim>& g) {
  static_assert(Mode != Eigen::Projective,
                "a projective map does not take a Gaussian to a Gaussian");
  const auto R = T.linear();
  Gaussian<Scalar, Dim> out;
  out.mean = R * g.mean + T.translation();
  out.cov = R * g.cov * R.transpose();
  symmetrize(out.cov);
  return out;
}

}  // namespace agrimot
