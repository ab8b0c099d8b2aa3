#pragma once
/// \file
/// Quantiles of the chi-square distribution, the gate on squared Mahalanobis distances (paper
/// §2.4.1: 7.82 is the 0.95 quantile for 3 degrees of freedom).

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "agrimot/core/error.hpp"
#include "agrimot/core/validation.hpp"

namespace agrimot {
namespace detail {

constexpr double pi = 3.14159265358979323846;

/// ln Γ*(a), the factor left over by Stirling's formula Γ(a) = √(2π/a) (a/e)^a Γ*(a), for a ≥ 10:
/// the asymptotic series of Abramowitz & Stegun 6.1.41 to the a⁻¹¹ term; the first omitted term
/// is below 1e-15 there.
inline double log_gamma_star(double a) {
  const double r = 1 / a;
  const double r2 = r * r;
  return r * (1.0 / 12 -
              r2 * (1.0 / 360 -
                    r2 * (1.0 / 1260 - r2 * (1.0 / 1680 - r2 * (1.0 / 1188 - r2 * 691 / 360360)))));
}

/// ln Γ(n/2) for n ≥ 1. Below a = n/2 = 10 the product Γ(a) = Γ(a₀) a₀ (a₀ + 1) ⋯ (a − 1) from
/// Γ(1) = 1 or Γ(1/2) = √π, which is exact to a few ulps; above, Stirling's formula.
inline double log_gamma_half(int n) {
  const double a = 0.5 * n;
  if (a < 10) {
    // Γ(a) = Γ(a₀) · ∏ (a₀ + k) for k = 0 … steps − 1, with a₀ = 1/2 or 1 and a = a₀ + steps.
    const bool odd = n % 2 != 0;
    const double a0 = odd ? 0.5 : 1.0;
    const int steps = odd ? (n - 1) / 2 : n / 2 - 1;
    double gamma = odd ? std::sqrt(pi) : 1.0;
    for (int k = 0; k < steps; ++k) gamma *= a0 + k;
    return std::log(gamma);
  }
  return 0.5 * std::log(2 * pi / a) + a * (std::log(a) - 1) + log_gamma_star(a);
}

/// ln(y^a e^{-y} / Γ(a)) at a = n/2, y = e^{log_y}; y times the gamma density. For a ≥ 10 it is
/// formed as √(a/2π) e^{-a D(y/a)} / Γ*(a) with D(t) = t − 1 − ln t ≥ 0, which avoids the
/// cancellation between a ln y, y and ln Γ(a), each of order a ln a.
inline double log_gamma_prefix(int n, double y, double log_y) {
  const double a = 0.5 * n;
  if (a < 10) return a * log_y - y - log_gamma_half(n);
  const double u = (y - a) / a;
  const double d = std::abs(u) < 0.5 ? u - std::log1p(u) : y / a - 1 - (log_y - std::log(a));
  return 0.5 * std::log(a / (2 * pi)) - log_gamma_star(a) - a * d;
}

/// Logarithms of the regularized incomplete gamma functions P(a, y) and Q(a, y) = 1 − P at
/// a = n/2, and of the prefix y^a e^{-y} / Γ(a).
struct GammaTailLogs {
  double lower;   ///< ln P(a, y)
  double upper;   ///< ln Q(a, y)
  double prefix;  ///< ln(y^a e^{-y} / Γ(a))
};

/// The terms a series or continued fraction may take at a = n/2 before it is declared not to
/// converge. Both need about 10 √a terms near y = a, where they are slowest.
inline long max_gamma_terms(int n) { return 100 + 20 * static_cast<long>(std::sqrt(0.5 * n)); }

[[noreturn]] inline void throw_gamma_no_convergence(int n, double y) {
  throw NumericalError("incomplete gamma function: no convergence at a = " + number_text(0.5 * n) +
                       ", y = " + number_text(y));
}

/// P(a, y) / (prefix / a) = Σₖ yᵏ / ((a + 1)⋯(a + k)), the series for y < a + 1 (all terms
/// positive).
inline double gamma_lower_series(int n, double y) {
  const double a = 0.5 * n;
  const long max_terms = max_gamma_terms(n);
  double term = 1;
  double sum = 1;
  for (long k = 1; term > sum * std::numeric_limits<double>::epsilon(); ++k) {
    if (k > max_terms) throw_gamma_no_convergence(n, y);
    term *= y / (a + static_cast<double>(k));
    sum += term;
  }
  return sum;
}

/// Q(a, y) / prefix as the continued fraction 1/(y+1−a− 1(1−a)/(y+3−a− 2(2−a)/(y+5−a− ⋯))),
/// evaluated by the modified Lentz method, for y ≥ a + 1.
inline double gamma_upper_fraction(int n, double y) {
  const double a = 0.5 * n;
  const long max_terms = max_gamma_terms(n);
  const double tiny = std::numeric_limits<double>::min() / std::numeric_limits<double>::epsilon();
  double b = y + 1 - a;
  double c = 1 / tiny;
  double d = 1 / b;
  double fraction = d;
  for (long k = 1;; ++k) {
    if (k > max_terms) throw_gamma_no_convergence(n, y);
    const double kd = static_cast<double>(k);
    const double numerator = -kd * (kd - a);
    b += 2;
    d = numerator * d + b;
    if (std::abs(d) < tiny) d = tiny;
    c = b + numerator / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1 / d;
    const double factor = d * c;
    fraction *= factor;
    if (std::abs(factor - 1) <= std::numeric_limits<double>::epsilon()) return fraction;
  }
}

/// ln P(a, y), ln Q(a, y) and the log prefix at a = n/2, y = e^{log_y} ≥ 0. The smaller tail is
/// computed directly (series below y = a + 1, continued fraction above) and the other as its
/// complement, so both carry full relative accuracy where they are below 1/2.
inline GammaTailLogs gamma_tail_logs(int n, double y, double log_y) {
  const double a = 0.5 * n;
  const double prefix = log_gamma_prefix(n, y, log_y);
  if (y < a + 1) {
    const double lower = prefix - std::log(a) + std::log(gamma_lower_series(n, y));
    return {lower, std::log1p(-std::exp(lower)), prefix};
  }
  const double upper = prefix + std::log(gamma_upper_fraction(n, y));
  return {std::log1p(-std::exp(upper)), upper, prefix};
}

/// Rough standard normal quantile, |error| < 4.5e-4 (Abramowitz & Stegun 26.2.23); only a start.
inline double normal_quantile_estimate(double p) {
  const double tail = std::min(p, 1 - p);
  const double t = std::sqrt(-2 * std::log(tail));
  const double z = t - (2.515517 + t * (0.802853 + t * 0.010328)) /
                           (1 + t * (1.432788 + t * (0.189269 + t * 0.001308)));
  return p < 0.5 ? -z : z;
}

/// Start for ln(x/2) in chi2_quantile: the larger of the Wilson–Hilferty approximation
/// x ≈ k (1 − 2/(9k) + z √(2/(9k)))³ and the bound y ≥ (p Γ(a + 1))^{1/a}, which follows from
/// P(a, y) ≤ y^a / Γ(a + 1) and is tight in the far lower tail where Wilson–Hilferty fails.
inline double chi2_log_start(double p, int dof) {
  const double a = 0.5 * dof;
  const double bound = (std::log(p) + log_gamma_half(dof) + std::log(a)) / a;
  const double v = 2.0 / (9.0 * dof);
  const double c = 1 - v + normal_quantile_estimate(p) * std::sqrt(v);
  if (c <= 0) return bound;
  return std::max(bound, std::log(a * c * c * c));
}

}  // namespace detail

/// The p-quantile of the chi-square distribution with `dof` degrees of freedom: the x with
/// P(dof/2, x/2) = p, where P is the regularized lower incomplete gamma function. Relative error
/// below 1e-13 for every 0 < p < 1 and dof ≥ 1 whose quantile is a normal double (≥ 2.2e-308; a
/// smaller one is rounded to a subnormal or 0). E.g. chi2_quantile(0.95, 3) = 7.814727903251179.
///
/// Newton's method on s = ln(x/2) with the residual ln P − ln p (p ≤ 1/2) or ln Q − ln(1 − p)
/// (p > 1/2). Both residuals are monotone and concave in s for every dof, so from any start the
/// iterates reach the root's far side in one step and then converge monotonically; steps are
/// capped at a factor e on x as a guard. Throws InvalidArgument unless 0 < p < 1 and dof ≥ 1.
inline double chi2_quantile(double p, int dof) {
  if (!(p > 0 && p < 1)) {
    throw InvalidArgument("chi2_quantile: p must lie in (0, 1), got " + detail::number_text(p));
  }
  if (dof < 1) {
    throw InvalidArgument("chi2_quantile: dof must be >= 1, got " + std::to_string(dof));
  }
  const bool lower = p <= 0.5;
  const double log_target = lower ? std::log(p) : std::log1p(-p);
  double s = detail::chi2_log_start(p, dof);
  for (int iteration = 0; iteration < 100; ++iteration) {
    const detail::GammaTailLogs tails = detail::gamma_tail_logs(dof, std::exp(s), s);
    const double log_tail = lower ? tails.lower : tails.upper;
    const double slope = (lower ? 1 : -1) * std::exp(tails.prefix - log_tail);
    const double step = std::clamp((log_tail - log_target) / slope, -1.0, 1.0);
    s -= step;
    if (std::abs(step) <= 1e-12) return 2 * std::exp(s);
  }
  throw NumericalError("chi2_quantile: no convergence for p = " + detail::number_text(p) +
                       ", dof = " + std::to_string(dof));
}

}  // namespace agrimot
