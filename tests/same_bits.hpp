#pragma once
// Bit-for-bit equality of numbers and Eigen matrices: NaN equals a NaN of the same bits, 0.0 is
// not -0.0. What the tests use where a result must be reproduced to the last bit.

#include <cstring>
#include <type_traits>

#include <Eigen/Core>

namespace agrimot::test {

/// Whether the numbers `a` and `b` have the same bits.
template <class Scalar, class = std::enable_if_t<std::is_arithmetic_v<Scalar>>>
bool same_bits(Scalar a, Scalar b) {
  return std::memcmp(&a, &b, sizeof(Scalar)) == 0;
}

/// Whether `a` and `b` have the same size and, coefficient by coefficient, the same bits.
template <class DerivedA, class DerivedB>
bool same_bits(const Eigen::MatrixBase<DerivedA>& a, const Eigen::MatrixBase<DerivedB>& b) {
  if (a.rows() != b.rows() || a.cols() != b.cols()) return false;
  for (Eigen::Index r = 0; r < a.rows(); ++r) {
    for (Eigen::Index c = 0; c < a.cols(); ++c) {
      if (!same_bits(a(r, c), b(r, c))) return false;
    }
  }
  return true;
}

}  // namespace agrimot::test
