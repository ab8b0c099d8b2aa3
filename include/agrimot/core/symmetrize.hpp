#pragma once
/// \file
/// Symmetrizing a covariance after arithmetic that is symmetric only in exact arithmetic
/// (F P Fᵀ, R Σ Rᵀ, the Joseph form): rounding leaves the two triangles a few ulps apart, and
/// repeated steps would let that difference grow.

#include <string>

#include <Eigen/Core>

#include "agrimot/core/error.hpp"

namespace agrimot {

/// Replaces the square matrix A by its symmetric part (A + Aᵀ)/2, in place. The result is exactly
/// symmetric (A(i,j) and A(j,i) are the same number) and the diagonal is unchanged. Throws
/// InvalidArgument for a non-square matrix.
template <class Derived>
void symmetrize(Eigen::MatrixBase<Derived>& A) {
  using Scalar = typename Derived::Scalar;
  static_assert(Derived::RowsAtCompileTime == Eigen::Dynamic ||
                    Derived::ColsAtCompileTime == Eigen::Dynamic ||
                    Derived::RowsAtCompileTime == Derived::ColsAtCompileTime,
                "only a square matrix can be symmetrized");
  if (A.rows() != A.cols()) {
    throw InvalidArgument("symmetrize: the matrix is " + std::to_string(A.rows()) + "x" +
                          std::to_string(A.cols()) + ", not square");
  }
  for (Eigen::Index j = 0; j < A.cols(); ++j) {
    for (Eigen::Index i = j + 1; i < A.rows(); ++i) {
      const Scalar mean = Scalar(0.5) * (A(i, j) + A(j, i));
      A(i, j) = mean;
      A(j, i) = mean;
    }
  }
}

}  // namespace agrimot
