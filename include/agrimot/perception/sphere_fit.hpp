#pragma once
/// \file
/// Sphere fitting for the visible cap of a fruit: a closed-form algebraic fit, Levenberg–Marquardt
/// refinement of the geometric (point-to-surface) distances, and an optional seeded RANSAC stage
/// for leaf or background points mixed into a mask.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include "agrimot/core/error.hpp"

namespace agrimot {

/// Outcome of fit_sphere.
enum class SphereFitStatus : std::uint8_t {
  ok,              ///< a sphere was fitted
  too_few_points,  ///< fewer than 4 points: a sphere is not determined
  collinear,       ///< the points coincide or lie on one line: no unique sphere
  coplanar,        ///< the points lie on one plane (a circle): no unique sphere
  no_consensus,    ///< RANSAC found no sphere within the radius bounds with 4 or more inliers
};

/// What the geometric refinement minimizes.
enum class SphereResidual : std::uint8_t {
  /// Signed distance to the surface, |p − c| − r: the usual geometric fit, right when the noise
  /// is along the surface normal (or isotropic).
  surface,
  /// Signed distance along the ray from the origin (the camera centre) to the point, between the
  /// point and where that ray meets the sphere: the maximum-likelihood fit for an organized depth
  /// cloud, whose points are exact pixel rays with noisy ranges. Fitted after, and starting from,
  /// the surface fit. Points must be in the camera frame (camera at the origin) and non-zero.
  range,
};

/// Settings of fit_sphere. Lengths are in the points' unit (metres in agrimot).
struct SphereFitOptions {
  SphereResidual residual = SphereResidual::surface;
  /// Levenberg–Marquardt iterations at most (0: the algebraic fit alone).
  int max_iterations = 50;
  /// Refinement stops when a step moves centre and radius by less than this fraction of the radius.
  double step_tolerance = 1e-10;
  /// The centred, scaled scatter's eigenvalues, as fractions of the largest, below which the
  /// points count as coplanar (smallest) or collinear (middle).
  double degeneracy_tolerance = 1e-10;

  /// Run RANSAC before the fit, so that points off the sphere (leaves, background) are dropped.
  bool ransac = false;
  /// A point is an inlier when its distance to the sphere's surface is at most this.
  double inlier_threshold = 0.005;
  /// Minimal samples (4 points each) RANSAC draws at most; it stops earlier once, at the best
  /// inlier ratio w so far, 1 − (1 − w⁴)^samples reaches ransac_confidence.
  int ransac_max_samples = 1000;
  double ransac_confidence = 0.999;
  /// RANSAC skips candidate spheres whose radius lies outside [min_radius, max_radius].
  double min_radius = 0;
  double max_radius = std::numeric_limits<double>::infinity();
  /// Seed of RANSAC's generator (std::mt19937_64, mapped to indices without library-specific
  /// distributions): equal seeds and inputs give equal results on every platform.
  std::uint64_t seed = 1;
};

/// Result of fit_sphere. When status is not ok, center holds the mean of the points (zero for
/// none), radius, rms and center_cov are zero and inliers is empty: defined, never NaN.
struct SphereFit {
  SphereFitStatus status = SphereFitStatus::too_few_points;
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  double radius = 0;
  /// Root mean square of the inliers' residuals (options.residual) at the solution.
  double rms = 0;
  /// Indices (into the input) of the points the fit used: all of them without RANSAC.
  std::vector<std::size_t> inliers;
  /// Covariance of the centre: residual variance s² = Σe²/(n − 4) times the centre block of the
  /// inverse Gauss–Newton matrix (JᵀJ)⁻¹ of the residuals at the solution. Large along the view
  /// ray for small caps.
  Eigen::Matrix3d center_cov = Eigen::Matrix3d::Zero();
  /// Levenberg–Marquardt iterations of the final fit (both stages with range residuals).
  int iterations = 0;

  bool ok() const noexcept { return status == SphereFitStatus::ok; }
};

namespace detail {

struct SphereEstimate {
  SphereFitStatus status = SphereFitStatus::ok;
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  double radius = 0;
};

inline Eigen::Vector3d mean_of(const std::vector<Eigen::Vector3d>& pts,
                               const std::vector<std::size_t>& idx) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (std::size_t i : idx) sum += pts[i];
  return idx.empty() ? sum : Eigen::Vector3d(sum / static_cast<double>(idx.size()));
}

/// Closed-form algebraic fit |p|² = 2 pᵀc + d of the points `idx`. The points are centred on
/// their mean m and scaled by their rms distance s to it, u = (p − m)/s; as Σu = 0 the normal
/// equations decouple into d = mean |u|² = 1 and M c = g with M = mean u uᵀ and
/// g = mean u|u|² / 2, a well-conditioned 3 × 3 system whose eigenvalues also reveal degeneracy.
inline SphereEstimate algebraic_sphere(const std::vector<Eigen::Vector3d>& pts,
                                       const std::vector<std::size_t>& idx, double tolerance) {
  const double n = static_cast<double>(idx.size());
  const Eigen::Vector3d m = mean_of(pts, idx);
  double ss = 0;
  for (std::size_t i : idx) ss += (pts[i] - m).squaredNorm();
  const double s = std::sqrt(ss / n);
  if (!(s > 0)) return {SphereFitStatus::collinear, m, 0};

  Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
  Eigen::Vector3d g = Eigen::Vector3d::Zero();
  for (std::size_t i : idx) {
    const Eigen::Vector3d u = (pts[i] - m) / s;
    M.noalias() += u * u.transpose();
    g += u * u.squaredNorm();
  }
  M /= n;
  g /= 2 * n;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(M);
  const Eigen::Vector3d& lambda = eig.eigenvalues();  // ascending; they sum to 1
  if (lambda(1) <= tolerance * lambda(2)) return {SphereFitStatus::collinear, m, 0};
  if (lambda(0) <= tolerance * lambda(2)) return {SphereFitStatus::coplanar, m, 0};
  const Eigen::Vector3d c =
      eig.eigenvectors() * (eig.eigenvectors().transpose() * g).cwiseQuotient(lambda);
  return {SphereFitStatus::ok, m + s * c, s * std::sqrt(1 + c.squaredNorm())};
}

/// Residual e of point p for the sphere (c, r), and its gradient j = ∂e/∂(c, r) when asked.
/// surface: e = |p − c| − r. range: with v = p/|p|, s = v·c and D = r² − |c|² + s², the ray
/// meets the sphere first at t = s − √D and e = |p| − t. A ray that misses (D < 0) gets
/// e = (|p| − s) ± √−D, the sign of |p| − s: continuous at D = 0, and never smaller in size than
/// at grazing incidence, so a candidate cannot lower its cost by letting rays miss.
inline double sphere_residual(const Eigen::Vector3d& p, const Eigen::Vector3d& c, double r,
                              SphereResidual kind, Eigen::Vector4d* j) {
  if (kind == SphereResidual::surface) {
    const Eigen::Vector3d d = p - c;
    const double dist = d.norm();
    if (j != nullptr) {
      *j << (dist > 0 ? Eigen::Vector3d(-d / dist) : Eigen::Vector3d::Zero()), -1;
    }
    return dist - r;
  }
  const double range = p.norm();
  const Eigen::Vector3d v = p / range;
  const double s = v.dot(c);
  const double D = r * r - c.squaredNorm() + s * s;
  const double q = std::sqrt(std::abs(D));
  // e = (range − s) + sign·√|D|; ∂√|D| = ±∂D / (2√|D|), ∂D/∂c = 2(s v − c), ∂D/∂r = 2r.
  const double sign = D >= 0 ? 1.0 : (range >= s ? -1.0 : 1.0);
  const double e = D >= 0 ? range - s + q : range - s - sign * q;
  if (j != nullptr) {
    const double q_safe = std::max(q, 1e-12 * r);
    *j << -v + sign * (s * v - c) / q_safe, sign * r / q_safe;
  }
  return e;
}

inline double sphere_cost(const std::vector<Eigen::Vector3d>& pts,
                          const std::vector<std::size_t>& idx, const Eigen::Vector3d& c, double r,
                          SphereResidual kind) {
  double cost = 0;
  for (std::size_t i : idx) {
    const double e = sphere_residual(pts[i], c, r, kind, nullptr);
    cost += e * e;
  }
  return cost;
}

/// Gauss–Newton matrix A = JᵀJ and gradient g = Jᵀe of the residuals with respect to (c, r).
inline void sphere_normal_equations(const std::vector<Eigen::Vector3d>& pts,
                                    const std::vector<std::size_t>& idx, const Eigen::Vector3d& c,
                                    double r, SphereResidual kind, Eigen::Matrix4d& A,
                                    Eigen::Vector4d& g) {
  A.setZero();
  g.setZero();
  Eigen::Vector4d j;
  for (std::size_t i : idx) {
    const double e = sphere_residual(pts[i], c, r, kind, &j);
    A.noalias() += j * j.transpose();
    g += e * j;
  }
}

struct RefinedSphere {
  Eigen::Vector3d center;
  double radius;
  double cost;
  Eigen::Matrix4d A;  // JᵀJ at the solution
  int iterations;
};

/// Levenberg–Marquardt on the residuals of `kind`, Marquardt's diagonal scaling; steps that do
/// not lower the cost or would make the radius non-positive are refused and the damping raised.
inline RefinedSphere refine_sphere(const std::vector<Eigen::Vector3d>& pts,
                                   const std::vector<std::size_t>& idx, const Eigen::Vector3d& c0,
                                   double r0, SphereResidual kind,
                                   const SphereFitOptions& options) {
  constexpr double lambda_max = 1e16;
  Eigen::Vector3d c = c0;
  double r = r0;
  double cost = sphere_cost(pts, idx, c, r, kind);
  double lambda = 1e-3;
  Eigen::Matrix4d A;
  Eigen::Vector4d g;
  int it = 0;
  bool converged = false;
  while (it < options.max_iterations && !converged) {
    ++it;
    sphere_normal_equations(pts, idx, c, r, kind, A, g);
    bool moved = false;
    while (lambda <= lambda_max && !moved && !converged) {
      Eigen::Matrix4d damped = A;
      damped.diagonal() *= 1 + lambda;
      const Eigen::Vector4d delta = damped.ldlt().solve(-g);
      if (!delta.allFinite()) {
        lambda *= 10;
        continue;
      }
      if (delta.norm() <= options.step_tolerance * r) {
        converged = true;
        continue;
      }
      const Eigen::Vector3d c_new = c + delta.head<3>();
      const double r_new = r + delta(3);
      const double cost_new = r_new > 0 ? sphere_cost(pts, idx, c_new, r_new, kind)
                                        : std::numeric_limits<double>::infinity();
      if (cost_new < cost) {
        c = c_new;
        r = r_new;
        cost = cost_new;
        lambda = std::max(lambda / 10, 1e-12);
        moved = true;
      } else {
        lambda *= 10;
      }
    }
    if (!moved) converged = true;  // no step lowers the cost: at the minimum to precision
  }
  sphere_normal_equations(pts, idx, c, r, kind, A, g);
  return {c, r, cost, A, it};
}

/// s² (JᵀJ)⁻¹, centre block. Eigenvalues of JᵀJ are floored at 1e-14 of the largest, so a nearly
/// flat cap gives a very large but finite covariance.
inline Eigen::Matrix3d sphere_center_covariance(const Eigen::Matrix4d& A, double cost,
                                                std::size_t n) {
  if (n <= 4) return Eigen::Matrix3d::Zero();
  const double s2 = cost / static_cast<double>(n - 4);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eig(A);
  const double floor = 1e-14 * eig.eigenvalues().maxCoeff();
  const Eigen::Vector4d inv = eig.eigenvalues().cwiseMax(floor).cwiseInverse();
  const Eigen::Matrix4d cov =
      s2 * eig.eigenvectors() * inv.asDiagonal() * eig.eigenvectors().transpose();
  const Eigen::Matrix3d cc = cov.topLeftCorner<3, 3>();
  return 0.5 * (cc + cc.transpose());
}

/// Uniform index below n from a 64-bit engine by rejection, so the sequence depends on the
/// engine (whose output the standard fixes) and not on the library's distributions.
inline std::size_t uniform_index(std::mt19937_64& engine, std::size_t n) {
  const std::uint64_t bound = n;
  const std::uint64_t reject_below = (0 - bound) % bound;  // 2^64 mod n
  std::uint64_t x = engine();
  while (x < reject_below) x = engine();
  return static_cast<std::size_t>(x % bound);
}

/// MSAC: the candidate through 4 random points with the least truncated squared distance
/// Σ min(e², t²) wins. Returns its inliers (|e| ≤ t); empty when no candidate qualified.
inline std::vector<std::size_t> ransac_sphere_inliers(const std::vector<Eigen::Vector3d>& pts,
                                                      const SphereFitOptions& options) {
  const std::size_t n = pts.size();
  const double t2 = options.inlier_threshold * options.inlier_threshold;
  std::mt19937_64 engine(options.seed);
  std::vector<std::size_t> sample(4);
  std::vector<std::size_t> best;
  double best_score = std::numeric_limits<double>::infinity();
  long needed = options.ransac_max_samples;
  for (long drawn = 0; drawn < needed; ++drawn) {
    for (std::size_t k = 0; k < 4; ++k) {
      bool repeated = true;
      while (repeated) {
        sample[k] = uniform_index(engine, n);
        repeated = false;
        for (std::size_t q = 0; q < k; ++q) repeated = repeated || sample[q] == sample[k];
      }
    }
    const SphereEstimate s = algebraic_sphere(pts, sample, options.degeneracy_tolerance);
    if (s.status != SphereFitStatus::ok || s.radius < options.min_radius ||
        s.radius > options.max_radius) {
      continue;
    }
    double score = 0;
    for (const Eigen::Vector3d& p : pts) {
      const double e = (p - s.center).norm() - s.radius;
      score += std::min(e * e, t2);
    }
    if (!(score < best_score)) continue;
    best_score = score;
    best.clear();
    for (std::size_t i = 0; i < n; ++i) {
      const double e = (pts[i] - s.center).norm() - s.radius;
      if (e * e <= t2) best.push_back(i);
    }
    const double w = static_cast<double>(best.size()) / static_cast<double>(n);
    const double miss = std::log1p(-w * w * w * w);  // log of P(a sample is not all inliers)
    if (miss == 0) continue;                         // w⁴ below rounding: keep the current bound
    const double want = std::ceil(std::log1p(-options.ransac_confidence) / miss);
    if (want < static_cast<double>(needed)) needed = static_cast<long>(std::max(want, 1.0));
  }
  return best;
}

inline void check_sphere_fit_input(const std::vector<Eigen::Vector3d>& pts,
                                   const SphereFitOptions& o) {
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (!pts[i].allFinite()) {
      throw InvalidArgument("fit_sphere: point " + std::to_string(i) + " is not finite");
    }
    if (o.residual == SphereResidual::range && pts[i].isZero(0)) {
      throw InvalidArgument("fit_sphere: point " + std::to_string(i) +
                            " is the origin, which has no view ray (range residual)");
    }
  }
  const auto bad = [](double v) { return !std::isfinite(v) || v < 0; };
  if (o.max_iterations < 0 || bad(o.step_tolerance) || bad(o.degeneracy_tolerance)) {
    throw InvalidArgument("fit_sphere: iterations and tolerances must be finite and >= 0");
  }
  if (!o.ransac) return;
  if (!(o.inlier_threshold > 0) || !std::isfinite(o.inlier_threshold)) {
    throw InvalidArgument("fit_sphere: inlier_threshold must be finite and > 0");
  }
  if (o.ransac_max_samples < 1 || !(o.ransac_confidence > 0 && o.ransac_confidence < 1)) {
    throw InvalidArgument(
        "fit_sphere: ransac_max_samples must be >= 1 and ransac_confidence in (0, 1)");
  }
  if (bad(o.min_radius) || std::isnan(o.max_radius) || o.max_radius < o.min_radius) {
    throw InvalidArgument("fit_sphere: need 0 <= min_radius <= max_radius");
  }
}

}  // namespace detail

/// Fits a sphere to `pts` (see SphereFitOptions and SphereFit): algebraic least squares, then
/// geometric refinement by Levenberg–Marquardt (surface distances, then range residuals when
/// options.residual says so); with options.ransac, first a seeded MSAC search,
/// then the fit on its inliers, re-selecting the inliers of the refined sphere until they settle.
/// Throws InvalidArgument on a non-finite point or invalid options.
inline SphereFit fit_sphere(const std::vector<Eigen::Vector3d>& pts,
                            const SphereFitOptions& options = {}) {
  constexpr int max_reselections = 5;
  detail::check_sphere_fit_input(pts, options);
  std::vector<std::size_t> idx(pts.size());
  for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = i;
  SphereFit fit;
  fit.center = detail::mean_of(pts, idx);
  if (pts.size() < 4) return fit;
  if (options.ransac) {
    idx = detail::ransac_sphere_inliers(pts, options);
    if (idx.size() < 4) {
      fit.status = SphereFitStatus::no_consensus;
      return fit;
    }
  }
  for (int round = 0;; ++round) {
    const detail::SphereEstimate start =
        detail::algebraic_sphere(pts, idx, options.degeneracy_tolerance);
    if (start.status != SphereFitStatus::ok) {
      fit.status = start.status;
      return fit;
    }
    detail::RefinedSphere refined = detail::refine_sphere(pts, idx, start.center, start.radius,
                                                          SphereResidual::surface, options);
    if (options.residual == SphereResidual::range) {
      const int surface_iterations = refined.iterations;
      refined = detail::refine_sphere(pts, idx, refined.center, refined.radius,
                                      SphereResidual::range, options);
      refined.iterations += surface_iterations;
    }
    std::vector<std::size_t> reselected;
    if (options.ransac) {
      const double t = options.inlier_threshold;
      for (std::size_t i = 0; i < pts.size(); ++i) {
        if (std::abs((pts[i] - refined.center).norm() - refined.radius) <= t) {
          reselected.push_back(i);
        }
      }
    }
    if (!options.ransac || reselected == idx || round == max_reselections) {
      fit.status = SphereFitStatus::ok;
      fit.center = refined.center;
      fit.radius = refined.radius;
      fit.rms = std::sqrt(refined.cost / static_cast<double>(idx.size()));
      fit.center_cov = detail::sphere_center_covariance(refined.A, refined.cost, idx.size());
      fit.iterations = refined.iterations;
      fit.inliers = std::move(idx);
      return fit;
    }
    if (reselected.size() < 4) {
      fit.status = SphereFitStatus::no_consensus;
      return fit;
    }
    idx = std::move(reselected);
  }
}

}  // namespace agrimot
