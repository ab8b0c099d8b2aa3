#pragma once
/// \file
/// Validation of cost entries handed to the assignment solver.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>

#include "agrimot/core/error.hpp"

namespace agrimot {
namespace detail {

/// Largest finite cost magnitude accepted; keeps every sum of dual potentials far from overflow.
constexpr double max_abs_cost = 1e300;

/// Throws InvalidArgument naming entry (row, col), which is NaN, -inf or beyond max_abs_cost.
[[noreturn]] inline void throw_invalid_cost(double x, long long row, long long col) {
  const char* what = std::isnan(x) ? "is NaN" : x < 0 ? "is below -1e300" : "is above 1e300";
  throw InvalidArgument("solve_assignment: cost(" + std::to_string(row) + ", " +
                        std::to_string(col) + ") " + what +
                        "; costs must be finite with |c| <= 1e300, or +inf for a forbidden pair");
}

/// True for +inf (a forbidden pair), false for an ordinary cost; throws for anything else.
inline bool is_forbidden(double x, long long row, long long col) {
  if (x == std::numeric_limits<double>::infinity()) return true;
  if (!(std::abs(x) <= max_abs_cost)) throw_invalid_cost(x, row, col);
  return false;
}

/// True when the n doubles at c are all +inf (forbidden pairs). No early exit, so that the loop
/// vectorises.
inline bool all_forbidden(const double* c, int n) {
  bool all = true;
  for (int k = 0; k < n; ++k) all &= c[k] == std::numeric_limits<double>::infinity();
  return all;
}

/// True when the n doubles at c are all finite with |c| <= max_abs_cost.
inline bool all_ordinary(const double* c, std::size_t n) {
  return std::all_of(c, c + n, [](double x) { return std::abs(x) <= max_abs_cost; });
}

}  // namespace detail
}  // namespace agrimot
