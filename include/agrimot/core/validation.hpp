#pragma once
/// \file
/// Checks on values handed to the library: finite numbers, symmetric and positive definite
/// covariances, well-formed Gaussians. Each throws agrimot::InvalidArgument with a message that
/// names the value and what is wrong with it. On valid input a check is a few comparisons (and one
/// Cholesky factorization for definiteness) with no allocation, cheap enough for every detection.

#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "agrimot/core/error.hpp"
#include "agrimot/core/gaussian.hpp"
#include "agrimot/core/small_cholesky.hpp"

namespace agrimot {
namespace detail {

/// Decimal text of a number that reads back to the same value, for error messages.
template <class Scalar>
std::string number_text(Scalar value) {
  std::ostringstream out;
  out.precision(std::numeric_limits<Scalar>::max_digits10);
  out << value;
  return out.str();
}

/// Throws InvalidArgument("<what> <part>: <problem>"); `what` and `part` may be null.
[[noreturn]] inline void throw_invalid(const char* what, const char* part,
                                       const std::string& problem) {
  std::string message = what != nullptr ? what : "value";
  if (part != nullptr) message += std::string(" ") + part;
  throw InvalidArgument(message + ": " + problem);
}

/// Throws for the first entry of `m` that is not finite (there must be one). Out of line, so that
/// the checks on valid input stay small enough to inline.
template <class Derived>
[[noreturn, gnu::noinline, gnu::cold]] void throw_non_finite(const Eigen::MatrixBase<Derived>& m,
                                                             const char* what, const char* part) {
  for (Eigen::Index j = 0; j < m.cols(); ++j) {
    for (Eigen::Index i = 0; i < m.rows(); ++i) {
      if (!std::isfinite(m(i, j))) {
        throw_invalid(what, part,
                      "entry (" + std::to_string(i) + ", " + std::to_string(j) + ") is " +
                          number_text(m(i, j)) + ", not a finite number");
      }
    }
  }
  throw_invalid(what, part, "holds an entry that is not a finite number");
}

template <class Derived>
void check_finite(const Eigen::MatrixBase<Derived>& m, const char* what, const char* part) {
  if (!m.allFinite()) throw_non_finite(m, what, part);
}

template <class Derived>
void check_square(const Eigen::MatrixBase<Derived>& m, const char* what, const char* part) {
  static_assert(Derived::RowsAtCompileTime == Eigen::Dynamic ||
                    Derived::ColsAtCompileTime == Eigen::Dynamic ||
                    Derived::RowsAtCompileTime == Derived::ColsAtCompileTime,
                "a covariance must be a square matrix");
  if (m.rows() != m.cols()) {
    throw_invalid(what, part,
                  "is " + std::to_string(m.rows()) + "x" + std::to_string(m.cols()) +
                      ", not a square matrix");
  }
}

template <class Derived>
void check_symmetric(const Eigen::MatrixBase<Derived>& m, const char* what, const char* part,
                     typename Derived::RealScalar relative_tolerance) {
  check_square(m, what, part);
  const auto bound = relative_tolerance * m.cwiseAbs().maxCoeff();
  for (Eigen::Index j = 0; j < m.cols(); ++j) {
    for (Eigen::Index i = j + 1; i < m.rows(); ++i) {
      const auto difference = std::abs(m(i, j) - m(j, i));
      if (difference <= bound) continue;  // a NaN fails here
      throw_invalid(what, part,
                    "is not symmetric: |A(" + std::to_string(i) + "," + std::to_string(j) +
                        ") - A(" + std::to_string(j) + "," + std::to_string(i) +
                        ")| = " + number_text(difference) + " exceeds " +
                        number_text(relative_tolerance) + " * max |A| = " + number_text(bound));
    }
  }
}

template <class Derived>
void check_positive_definite(const Eigen::MatrixBase<Derived>& m, const char* what,
                             const char* part) {
  check_square(m, what, part);
  constexpr int n = Derived::RowsAtCompileTime;
  if constexpr (n != Eigen::Dynamic && n == Derived::ColsAtCompileTime) {
    using Scalar = typename Derived::Scalar;
    if (SmallCholesky<Scalar, n>(Eigen::Matrix<Scalar, n, n>(m)).ok()) return;
  } else {
    const Eigen::LLT<typename Derived::PlainObject> llt(m);
    // A NaN or inf in the lower triangle does not always make the factorization report failure,
    // but it always reaches the diagonal of the factor.
    if (llt.info() == Eigen::Success && llt.matrixLLT().diagonal().allFinite()) return;
  }
  throw_invalid(what, part, "is not positive definite (its Cholesky factorization fails)");
}

/// Whether validate() accepts g, with the same tests: the fast path for valid input, with no
/// branch on the entries before the factorization's. x − x is 0 for a finite x and NaN for a NaN
/// or an inf, so one sum tells whether every entry is finite.
template <class Scalar, int N>
bool is_valid(const Gaussian<Scalar, N>& g, Scalar relative_tolerance) noexcept {
  Scalar zero = 0;
  for (int i = 0; i < N; ++i) zero += g.mean(i) - g.mean(i);
  for (int j = 0; j < N; ++j) {
    for (int i = 0; i < N; ++i) zero += g.cov(i, j) - g.cov(i, j);
  }
  if (!(zero == 0)) return false;
  const Scalar bound = relative_tolerance * g.cov.cwiseAbs().maxCoeff();
  bool symmetric = true;
  for (int j = 0; j < N; ++j) {
    for (int i = j + 1; i < N; ++i) symmetric &= std::abs(g.cov(i, j) - g.cov(j, i)) <= bound;
  }
  return symmetric && SmallCholesky<Scalar, N>(g.cov).ok();
}

}  // namespace detail

/// Default relative tolerance of require_symmetric(): √ε of the scalar type (1.5e-8 for double,
/// 3.5e-4 for float), loose enough for covariances computed as J Σ Jᵀ without symmetrizing or
/// printed with fewer digits, tight enough to reject a mistyped entry.
template <class Scalar>
Scalar default_symmetry_tolerance() {
  return std::sqrt(std::numeric_limits<Scalar>::epsilon());
}

/// Throws InvalidArgument unless `value` is finite and ≥ 0 (time steps, noise intensities).
template <class Scalar>
void require_non_negative(Scalar value, const char* what) {
  if (value >= Scalar(0) && value <= std::numeric_limits<Scalar>::max()) return;
  detail::throw_invalid(what, nullptr,
                        "must be finite and >= 0, got " + detail::number_text(value));
}

/// Throws InvalidArgument unless every entry of the vector or matrix is finite; the message names
/// the first offending entry.
template <class Derived>
void require_finite(const Eigen::MatrixBase<Derived>& m, const char* what) {
  detail::check_finite(m, what, nullptr);
}

/// Throws InvalidArgument unless `m` is square and max |m(i,j) − m(j,i)| ≤ relative_tolerance ·
/// max |m(i,j)| (a NaN entry fails).
template <class Derived>
void require_symmetric(const Eigen::MatrixBase<Derived>& m, const char* what,
                       typename Derived::RealScalar relative_tolerance =
                           default_symmetry_tolerance<typename Derived::RealScalar>()) {
  detail::check_symmetric(m, what, nullptr, relative_tolerance);
}

/// Throws InvalidArgument unless the Cholesky factorization of `m` succeeds with a finite factor.
/// Only the lower triangle is read: check symmetry first (require_symmetric) when that is in doubt.
template <class Derived>
void require_positive_definite(const Eigen::MatrixBase<Derived>& m, const char* what) {
  detail::check_positive_definite(m, what, nullptr);
}

/// Throws InvalidArgument unless the mean and covariance are finite and the covariance is
/// symmetric (default tolerance) and positive definite: the precondition of the Kalman filter and
/// the cost models on every Gaussian that enters the library.
template <class Scalar, int N>
void validate(const Gaussian<Scalar, N>& g, const char* what) {
  if (detail::is_valid(g, default_symmetry_tolerance<Scalar>())) return;
  detail::check_finite(g.mean, what, "mean");
  detail::check_finite(g.cov, what, "covariance");
  detail::check_symmetric(g.cov, what, "covariance", default_symmetry_tolerance<Scalar>());
  detail::check_positive_definite(g.cov, what, "covariance");
}

}  // namespace agrimot
