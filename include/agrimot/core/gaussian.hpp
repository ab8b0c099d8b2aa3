#pragma once
/// \file
/// A multivariate Gaussian: the position of a detection or a track (paper, §2.3–2.4).

#include <Eigen/Core>

namespace agrimot {

/// N-dimensional Gaussian with public mean and covariance, usable as an aggregate:
/// `Gaussian3d g{mean, cov};`.
template <class Scalar, int N>
struct Gaussian {
  using Vector = Eigen::Matrix<Scalar, N, 1>;
  using Matrix = Eigen::Matrix<Scalar, N, N>;

  Vector mean = Vector::Zero();
  Matrix cov = Matrix::Zero();
};

using Gaussian3d = Gaussian<double, 3>;
using Gaussian3f = Gaussian<float, 3>;

}  // namespace agrimot
