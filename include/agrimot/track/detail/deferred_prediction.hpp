#pragma once
/// \file
/// Many prediction steps at once, for motion models where k steps can be applied later with the
/// very numbers that k eager steps give: the tracker then predicts only the tracks it touches.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "agrimot/core/gaussian.hpp"
#include "agrimot/filter/constant_position.hpp"

namespace agrimot {
namespace detail {

/// The spacing of the floating-point numbers at s > 0, and the end of the range [., top) where
/// that spacing holds (subnormals share the spacing of the smallest normal binade).
template <class Scalar>
struct Spacing {
  Scalar ulp;
  Scalar top;
};

template <class Scalar>
Spacing<Scalar> spacing_at(Scalar s) noexcept {
  using Limits = std::numeric_limits<Scalar>;
  const int e = std::max(std::ilogb(s), Limits::min_exponent - 1);
  const Scalar top = e + 1 < Limits::max_exponent ? std::ldexp(Scalar(1), e + 1) : Limits::max();
  return {std::ldexp(Scalar(1), e - (Limits::digits - 1)), top};
}

/// The value of s after k additions of q, each rounded, exactly as a loop `s = s + q` computes
/// it, in O(log) time instead of O(k). Needs s > 0, q >= 0 (both finite) and k >= 0.
///
/// Within one binade [2^e, 2^(e+1)) every value is a multiple of the spacing u, and s + q rounds
/// to s + m·u or s + (m + 1)·u with m = floor(q / u). Which of the two depends on s only when q is
/// exactly halfway (a tie, rounded to the even multiple), and after one addition inside the binade
/// the parity no longer changes: from the second addition on, every addition adds the same δ. So
/// the loop takes two additions, then jumps over as many δ as fit while the sum stays at least one
/// spacing below the binade's end (each such sum is exact), and goes on in the next binade. One or
/// two additions, the common case, cost one or two additions.
template <class Scalar>
Scalar repeated_sum(Scalar s, Scalar q, std::int64_t k) noexcept {
  if (q == 0) return s;
  while (k > 0) {
    const Scalar s1 = s + q;
    if (--k == 0) return s1;
    const Scalar s2 = s1 + q;
    if (--k == 0) return s2;
    const Spacing<Scalar> at = spacing_at(s);
    if (!(s2 < at.top)) {  // left the binade of s: go on from there
      s = s2;
      if (!(s < std::numeric_limits<Scalar>::infinity())) return s;
      continue;
    }
    // s, s1 and s2 lie in one binade, so s1 - s and s2 - s1 are exact and every later addition
    // in this binade adds delta.
    const Scalar delta = s2 - s1;
    s = s2;
    if (delta == 0) return s;                 // q is absorbed from here on
    const Scalar room = at.top - at.ulp - s;  // exact: multiples of u in one binade
    if (room < delta) continue;
    // room / delta < 2^digits, so the count and each product jumps·δ are exact; the quotient is
    // rounded, so step back if it overshoots.
    auto jumps = std::min(static_cast<std::int64_t>(std::floor(room / delta)), k);
    while (jumps > 0 && static_cast<Scalar>(jumps) * delta > room) --jumps;
    s += static_cast<Scalar>(jumps) * delta;
    k -= jumps;
  }
  return s;
}

/// Prediction over k steps at once, for models where that equals k single steps to the last bit.
/// The primary template has none: such models are predicted every frame.
template <class Model>
struct DeferredPrediction {
  static constexpr bool available = false;
};

/// ConstantPosition: F = I and Q = q·I per step, so a step adds q to each variance and changes
/// nothing else (I·P·Iᵀ and the symmetrisation are exact); k steps are k rounded additions.
template <class Scalar, int N>
struct DeferredPrediction<ConstantPosition<Scalar, N>> {
  static constexpr bool available = true;

  static void apply(const ConstantPosition<Scalar, N>& model, Gaussian<Scalar, N>& x,
                    std::int64_t steps) noexcept {
    if (steps == 1) {  // the common case, one frame since the last look
      for (int i = 0; i < N; ++i) x.cov(i, i) += model.q;
      return;
    }
    for (int i = 0; i < N; ++i) x.cov(i, i) = repeated_sum(x.cov(i, i), model.q, steps);
  }

  /// Process noise variance added to each axis per step.
  static Scalar noise_per_step(const ConstantPosition<Scalar, N>& model) noexcept {
    return model.q;
  }
};

}  // namespace detail
}  // namespace agrimot
