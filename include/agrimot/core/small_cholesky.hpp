#pragma once
/// \file
/// Cholesky factorisation of a small fixed-size symmetric matrix, A = L Lᵀ.

#include <Eigen/Core>
#include <cmath>

namespace agrimot {

/// The lower-triangular factor L of a symmetric positive definite n × n matrix (n fixed and
/// small: 3 for a position covariance), and solves with it. Only the lower triangle of A is read.
/// The loops have compile-time bounds and unroll; Eigen::LLT runs its general loop and also
/// computes an L1 norm for a condition estimate, several times the work at this size. The
/// reciprocals of the diagonal are kept, so that every solve multiplies: a division has four
/// times a multiplication's latency and the substitutions chain them.
template <class Scalar, int n>
class SmallCholesky {
 public:
  using Matrix = Eigen::Matrix<Scalar, n, n>;
  using Vector = Eigen::Matrix<Scalar, n, 1>;

  /// No factor yet: ok() is false until compute().
  SmallCholesky() = default;
  /// Factors A, as compute(A).
  explicit SmallCholesky(const Matrix& A) { compute(A); }

  /// Factors A, replacing any earlier factor; ok() tells whether A was positive definite. A NaN
  /// or inf anywhere in the lower triangle makes a pivot non-finite or non-positive, so it is
  /// reported too. Refactoring in place spares a container of factors a copy of each.
  void compute(const Matrix& A) {
    ok_ = false;
    L_.setZero();
    for (int j = 0; j < n; ++j) {
      Scalar pivot = A(j, j);
      for (int p = 0; p < j; ++p) pivot -= L_(j, p) * L_(j, p);
      if (!(pivot > 0 && std::isfinite(pivot))) return;
      L_(j, j) = std::sqrt(pivot);
      inverse_diagonal_(j) = Scalar(1) / L_(j, j);
      for (int i = j + 1; i < n; ++i) {
        Scalar v = A(i, j);
        for (int p = 0; p < j; ++p) v -= L_(i, p) * L_(j, p);
        L_(i, j) = v * inverse_diagonal_(j);
      }
    }
    ok_ = true;
  }

  /// True when A was positive definite and its factor is finite.
  bool ok() const noexcept { return ok_; }
  /// L, lower triangular (zero above the diagonal).
  const Matrix& factor() const noexcept { return L_; }

  /// L⁻¹ b by forward substitution: its squared norm is bᵀ A⁻¹ b.
  Vector solve_lower(const Vector& b) const {
    Vector w;
    for (int i = 0; i < n; ++i) {
      Scalar v = b(i);
      for (int p = 0; p < i; ++p) v -= L_(i, p) * w(p);
      w(i) = v * inverse_diagonal_(i);
    }
    return w;
  }

  /// A⁻¹ B for every column of B, in place: forward then back substitution.
  template <int cols>
  void solve_in_place(Eigen::Matrix<Scalar, n, cols>& B) const {
    for (int c = 0; c < B.cols(); ++c) {
      B.col(c) = solve_lower(B.col(c));
      for (int i = n - 1; i >= 0; --i) {
        Scalar v = B(i, c);
        for (int p = i + 1; p < n; ++p) v -= L_(p, i) * B(p, c);
        B(i, c) = v * inverse_diagonal_(i);
      }
    }
  }

 private:
  Matrix L_ = Matrix::Zero();
  Vector inverse_diagonal_ = Vector::Zero();  ///< 1 / L(i, i)
  bool ok_ = false;
};

}  // namespace agrimot
