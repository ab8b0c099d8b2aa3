#pragma once
/// \file
/// Sphere fitting for the visible cap of a fruit: a closed-form algebraic fit, geometric refinement
/// (Newton's method on the point-to-surface distances, Levenberg–Marquardt on the range
/// residuals), and an optional seeded RANSAC stage for leaf or background points mixed into a mask.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <type_traits>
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
  /// The sphere or its centre covariance is beyond the range of the scalar (double: points
  /// about 1e150 or more from the origin, whose covariance in m² exceeds 1e308).
  out_of_range,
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
  /// The residuals the geometric refinement minimizes.
  SphereResidual residual = SphereResidual::surface;
  /// Refinement iterations at most, each ending with an accepted step (0: the algebraic fit alone).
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
  /// Probability, in (0, 1), with which RANSAC should have drawn one sample of inliers only.
  double ransac_confidence = 0.999;
  /// RANSAC skips candidate spheres whose radius lies outside [min_radius, max_radius].
  double min_radius = 0;
  /// Upper bound of the candidates' radii (see min_radius).
  double max_radius = std::numeric_limits<double>::infinity();
  /// Seed of RANSAC's generator (std::mt19937_64, mapped to indices without library-specific
  /// distributions): equal seeds and inputs give equal results on every platform.
  std::uint64_t seed = 1;
};

/// Result of fit_sphere on points of type Eigen::Matrix<Scalar, 3, 1>: SphereFit for double,
/// SphereFitf for float. When status is not ok, center holds the mean of the points (zero for
/// none), radius, rms and center_cov are zero and inliers is empty: defined, never NaN.
template <class Scalar>
struct BasicSphereFit {
  /// The points' and the centre's type.
  using Vector3 = Eigen::Matrix<Scalar, 3, 1>;
  /// The centre covariance's type.
  using Matrix3 = Eigen::Matrix<Scalar, 3, 3>;

  /// ok, or why no sphere was fitted.
  SphereFitStatus status = SphereFitStatus::too_few_points;
  /// Centre of the sphere (the points' unit).
  Vector3 center = Vector3::Zero();
  /// Radius of the sphere.
  Scalar radius = 0;
  /// Root mean square of the inliers' residuals (options.residual) at the solution.
  Scalar rms = 0;
  /// Indices (into the input) of the points the fit used: all of them without RANSAC.
  std::vector<std::size_t> inliers;
  /// Covariance of the centre: residual variance s² = Σe²/(n − 4) times the centre block of the
  /// inverse Gauss–Newton matrix (JᵀJ)⁻¹ of the residuals at the solution. Large along the view
  /// ray for small caps.
  Matrix3 center_cov = Matrix3::Zero();
  /// Refinement iterations of the final fit (both stages with range residuals).
  int iterations = 0;

  /// Whether a sphere was fitted (status ok).
  bool ok() const noexcept { return status == SphereFitStatus::ok; }
};

/// Sphere fit of double points.
using SphereFit = BasicSphereFit<double>;
/// Sphere fit of float points, computed in float.
using SphereFitf = BasicSphereFit<float>;

// Every function below that solves or decomposes a matrix is a template on the points' scalar, so
// that Eigen's eigensolvers and LDLᵀ are compiled only by the translation units that fit spheres,
// not by every one that includes this header.
namespace detail {

template <class Scalar>
struct SphereEstimate {
  SphereFitStatus status = SphereFitStatus::ok;
  Eigen::Matrix<Scalar, 3, 1> center = Eigen::Matrix<Scalar, 3, 1>::Zero();
  Scalar radius = 0;
};

template <class Scalar>
Eigen::Matrix<Scalar, 3, 1> mean_of(const std::vector<Eigen::Matrix<Scalar, 3, 1>>& pts,
                                    const std::vector<std::size_t>& idx) {
  using Vector3 = Eigen::Matrix<Scalar, 3, 1>;
  Vector3 sum = Vector3::Zero();
  for (std::size_t i : idx) sum += pts[i];
  return idx.empty() ? sum : Vector3(sum / static_cast<Scalar>(idx.size()));
}

/// Closed-form algebraic fit |p|² = 2 pᵀc + d of the points `idx`. The points are centred on
/// their mean m and scaled by their rms distance s to it, u = (p − m)/s; as Σu = 0 the normal
/// equations decouple into d = mean |u|² = 1 and M c = g with M = mean u uᵀ and
/// g = mean u|u|² / 2, a well-conditioned 3 × 3 system whose eigenvalues also reveal degeneracy.
template <class Scalar>
SphereEstimate<Scalar> algebraic_sphere(const std::vector<Eigen::Matrix<Scalar, 3, 1>>& pts,
                                        const std::vector<std::size_t>& idx, Scalar tolerance) {
  using Vector3 = Eigen::Matrix<Scalar, 3, 1>;
  using Matrix3 = Eigen::Matrix<Scalar, 3, 3>;
  const Scalar n = static_cast<Scalar>(idx.size());
  const Vector3 m = mean_of(pts, idx);
  Scalar ss = 0;
  for (std::size_t i : idx) ss += (pts[i] - m).squaredNorm();
  const Scalar s = std::sqrt(ss / n);
  if (!(s > 0)) return {SphereFitStatus::collinear, m, 0};

  Matrix3 M = Matrix3::Zero();
  Vector3 g = Vector3::Zero();
  for (std::size_t i : idx) {
    const Vector3 u = (pts[i] - m) / s;
    M.noalias() += u * u.transpose();
    g += u * u.squaredNorm();
  }
  M /= n;
  g /= 2 * n;
  const Eigen::SelfAdjointEigenSolver<Matrix3> eig(M);
  const Vector3& lambda = eig.eigenvalues();  // ascending; they sum to 1
  if (lambda(1) <= tolerance * lambda(2)) return {SphereFitStatus::collinear, m, 0};
  if (lambda(0) <= tolerance * lambda(2)) return {SphereFitStatus::coplanar, m, 0};
  const Vector3 c = eig.eigenvectors() * (eig.eigenvectors().transpose() * g).cwiseQuotient(lambda);
  return {SphereFitStatus::ok, m + s * c, s * std::sqrt(1 + c.squaredNorm())};
}

/// The points of one refinement, in fit order, as columns: x, y, z and, for the range residual,
/// what it needs of each point alone, computed once instead of in every Levenberg–Marquardt
/// pass (the sphere changes from pass to pass, the points do not): the range |p| and the unit
/// view ray v = p/|p|.
template <class Scalar>
struct RefinementPoints {
  using Column = Eigen::Array<Scalar, Eigen::Dynamic, 1>;
  Column x, y, z;
  Column range, vx, vy, vz;  // range residual only

  /// The points `idx` of `pts`, with their ranges and rays when `kind` is range.
  void assign(const std::vector<Eigen::Matrix<Scalar, 3, 1>>& pts,
              const std::vector<std::size_t>& idx, SphereResidual kind) {
    const auto n = static_cast<Eigen::Index>(idx.size());
    const Eigen::Index rays = kind == SphereResidual::range ? n : 0;
    x.resize(n);
    y.resize(n);
    z.resize(n);
    range.resize(rays);
    vx.resize(rays);
    vy.resize(rays);
    vz.resize(rays);
    for (Eigen::Index i = 0; i < n; ++i) {
      const Eigen::Matrix<Scalar, 3, 1>& p = pts[idx[static_cast<std::size_t>(i)]];
      x(i) = p.x();
      y(i) = p.y();
      z(i) = p.z();
      if (rays == 0) continue;
      range(i) = p.norm();
      const Eigen::Matrix<Scalar, 3, 1> v = p / range(i);
      vx(i) = v.x();
      vy(i) = v.y();
      vz(i) = v.z();
    }
  }

  Eigen::Index size() const noexcept { return x.size(); }
};

/// Square roots of a column, correctly rounded as std::sqrt's are. Eigen's vectorised square
/// root of doubles is the processor's correctly rounded instruction; for floats, under
/// EIGEN_FAST_MATH (its default), it is an approximation, so float columns take std::sqrt.
template <class Derived>
auto correctly_rounded_sqrt(const Eigen::ArrayBase<Derived>& a) {
  using Scalar = typename Derived::Scalar;
  if constexpr (std::is_same<Scalar, double>::value) {
    return a.sqrt();
  } else {
    return a.unaryExpr([](Scalar v) { return std::sqrt(v); });
  }
}

/// Residuals e and their gradients j = ∂e/∂(c, r) of a block of at most `capacity` points.
template <class Scalar>
struct ResidualBlock {
  static constexpr int capacity = 128;
  using Column = Eigen::Array<Scalar, Eigen::Dynamic, 1, 0, capacity, 1>;
  Column e, jx, jy, jz, jr;
};

/// The residuals, and with `gradients` their gradients, of points [begin, begin + n) of `pts`
/// for the sphere (c, r). surface: e = |p − c| − r. range: with v the point's view ray,
/// s = v·c and D = r² − |c|² + s², the ray meets the sphere first at t = s − √D and
/// e = |p| − t. A ray that misses (D < 0) gets e = (|p| − s) ± √−D, the sign of |p| − s:
/// continuous at D = 0, and never smaller in size than at grazing incidence, so a candidate
/// cannot lower its cost by letting rays miss.
///
/// The block is computed column by column, each column in one array expression (several points
/// at a time where the processor can). Every point's values are the same sequence of correctly
/// rounded operations as a loop over the points would perform, |p − c|² and v·c summed x, y, z
/// from the left, and the passes below add them up in point order, so the fit is the same
/// whichever vector instructions compute it.
template <SphereResidual kind, class Scalar>
void residual_block(const RefinementPoints<Scalar>& pts, Eigen::Index begin, Eigen::Index n,
                    const Eigen::Matrix<Scalar, 3, 1>& c, Scalar r, bool gradients,
                    ResidualBlock<Scalar>& out) {
  using Column = typename ResidualBlock<Scalar>::Column;
  if (kind == SphereResidual::surface) {
    const Column dx = pts.x.segment(begin, n) - c.x();
    const Column dy = pts.y.segment(begin, n) - c.y();
    const Column dz = pts.z.segment(begin, n) - c.z();
    const Column dist = correctly_rounded_sqrt(dx * dx + dy * dy + dz * dz);
    out.e = dist - r;
    if (!gradients) return;
    out.jx = -dx / dist;
    out.jy = -dy / dist;
    out.jz = -dz / dist;
    out.jr.setConstant(n, Scalar(-1));
    if (!(dist > 0).all()) {  // a point at the centre: no direction, gradient 0 in c
      out.jx = (dist > 0).select(out.jx, Scalar(0));
      out.jy = (dist > 0).select(out.jy, Scalar(0));
      out.jz = (dist > 0).select(out.jz, Scalar(0));
    }
    return;
  }
  const auto range = pts.range.segment(begin, n);
  const auto vx = pts.vx.segment(begin, n);
  const auto vy = pts.vy.segment(begin, n);
  const auto vz = pts.vz.segment(begin, n);
  const Column s = vx * c.x() + vy * c.y() + vz * c.z();
  const Column D = (r * r - c.squaredNorm()) + s * s;
  const Column q = correctly_rounded_sqrt(D.abs());
  // e = (|p| − s) + sign·√|D|; ∂√|D| = ±∂D / (2√|D|), ∂D/∂c = 2(s v − c), ∂D/∂r = 2r.
  const Column miss_sign = (range >= s).select(Column::Constant(n, Scalar(-1)), Scalar(1));
  const Column sign = (D >= 0).select(Column::Constant(n, Scalar(1)), miss_sign);
  out.e = (D >= 0).select(range - s + q, range - s - sign * q);
  if (!gradients) return;
  const Column q_safe = q.max(Scalar(1e-12) * r);
  out.jx = -vx + sign * (s * vx - c.x()) / q_safe;
  out.jy = -vy + sign * (s * vy - c.y()) / q_safe;
  out.jz = -vz + sign * (s * vz - c.z()) / q_safe;
  out.jr = sign * r / q_safe;
}

/// Σe² over the points at the sphere (c, r), summed in point order.
template <SphereResidual kind, class Scalar>
Scalar sphere_cost(const RefinementPoints<Scalar>& pts, const Eigen::Matrix<Scalar, 3, 1>& c,
                   Scalar r) {
  ResidualBlock<Scalar> block;
  Scalar cost = 0;
  for (Eigen::Index b = 0; b < pts.size(); b += ResidualBlock<Scalar>::capacity) {
    const Eigen::Index n = std::min<Eigen::Index>(ResidualBlock<Scalar>::capacity, pts.size() - b);
    residual_block<kind>(pts, b, n, c, r, false, block);
    for (Eigen::Index i = 0; i < n; ++i) cost += block.e(i) * block.e(i);
  }
  return cost;
}

/// Gauss–Newton matrix A = JᵀJ and gradient g = Jᵀe of the residuals with respect to (c, r),
/// summed in point order.
template <SphereResidual kind, class Scalar>
void sphere_normal_equations(const RefinementPoints<Scalar>& pts,
                             const Eigen::Matrix<Scalar, 3, 1>& c, Scalar r,
                             Eigen::Matrix<Scalar, 4, 4>& A, Eigen::Matrix<Scalar, 4, 1>& g) {
  ResidualBlock<Scalar> block;
  A.setZero();
  g.setZero();
  for (Eigen::Index b = 0; b < pts.size(); b += ResidualBlock<Scalar>::capacity) {
    const Eigen::Index n = std::min<Eigen::Index>(ResidualBlock<Scalar>::capacity, pts.size() - b);
    residual_block<kind>(pts, b, n, c, r, true, block);
    for (Eigen::Index i = 0; i < n; ++i) {
      const Eigen::Matrix<Scalar, 4, 1> j(block.jx(i), block.jy(i), block.jz(i), block.jr(i));
      A.noalias() += j * j.transpose();
      g += block.e(i) * j;
    }
  }
}

template <class Scalar>
struct RefinedSphere {
  Eigen::Matrix<Scalar, 3, 1> center;
  Scalar radius;
  Scalar cost;
  Eigen::Matrix<Scalar, 4, 4> A;  // JᵀJ at the solution
  int iterations;
};

/// Levenberg–Marquardt on the residuals of `kind`, Marquardt's diagonal scaling; steps that do
/// not lower the cost or would make the radius non-positive are refused and the damping raised.
/// Each candidate costs one pass over the points (sphere_cost).
template <SphereResidual kind, class Scalar>
RefinedSphere<Scalar> refine_sphere(const RefinementPoints<Scalar>& pts,
                                    const Eigen::Matrix<Scalar, 3, 1>& c0, Scalar r0,
                                    const SphereFitOptions& options) {
  using Vector3 = Eigen::Matrix<Scalar, 3, 1>;
  using Vector4 = Eigen::Matrix<Scalar, 4, 1>;
  using Matrix4 = Eigen::Matrix<Scalar, 4, 4>;
  const Scalar lambda_max = Scalar(1e16);
  const Scalar step_tolerance = static_cast<Scalar>(options.step_tolerance);
  Vector3 c = c0;
  Scalar r = r0;
  Scalar cost = sphere_cost<kind>(pts, c, r);
  Scalar lambda = Scalar(1e-3);
  Matrix4 A;
  Vector4 g;
  int it = 0;
  bool converged = false;
  while (it < options.max_iterations && !converged) {
    ++it;
    sphere_normal_equations<kind>(pts, c, r, A, g);
    bool moved = false;
    while (lambda <= lambda_max && !moved && !converged) {
      Matrix4 damped = A;
      damped.diagonal() *= 1 + lambda;
      const Vector4 delta = damped.ldlt().solve(-g);
      if (!delta.allFinite()) {
        lambda *= 10;
        continue;
      }
      if (delta.norm() <= step_tolerance * r) {
        converged = true;
        continue;
      }
      const Vector3 c_new = c + delta.template head<3>();
      const Scalar r_new = r + delta(3);
      const Scalar cost_new = r_new > 0 ? sphere_cost<kind>(pts, c_new, r_new)
                                        : std::numeric_limits<Scalar>::infinity();
      if (cost_new < cost) {
        c = c_new;
        r = r_new;
        cost = cost_new;
        lambda = std::max(lambda / 10, Scalar(1e-12));
        moved = true;
      } else {
        lambda *= 10;
      }
    }
    if (!moved) converged = true;  // no step lowers the cost: at the minimum to precision
  }
  sphere_normal_equations<kind>(pts, c, r, A, g);
  return {c, r, cost, A, it};
}

/// Cost Σe², gradient g = Jᵀe, Gauss–Newton matrix A = JᵀJ and Hessian H = A + Σ e ∇²e of the
/// surface residuals at one sphere (each half the cost's own gradient and Hessian).
template <class Scalar>
struct SurfacePass {
  Scalar cost = 0;
  Eigen::Matrix<Scalar, 4, 1> g = Eigen::Matrix<Scalar, 4, 1>::Zero();
  Eigen::Matrix<Scalar, 4, 4> A = Eigen::Matrix<Scalar, 4, 4>::Zero();
  Eigen::Matrix<Scalar, 4, 4> H = Eigen::Matrix<Scalar, 4, 4>::Zero();
};

/// One pass over the points at the sphere (c, r), summed in point order. With d = p − c,
/// u = d/|d| and e = |d| − r, a point's gradient is j = (−u, −1) and e ∇²e = (e/|d|) [[I − uuᵀ, 0],
/// [0, 0]], so that
///   A = [[Σ uuᵀ, Σ u], [Σ uᵀ, n]],  g = −(Σ e u, Σ e),  H = A + [[Σ (e/|d|) (I − uuᵀ), 0], [0, 0]]
///     = A with its centre block replaced by r Σ uuᵀ/|d| + Σ (e/|d|) I  (as 1 − e/|d| = r/|d|).
/// These 21 sums are what a point adds; a point at the centre adds no direction (u and 1/|d| are
/// taken as 0). Each block's columns are array expressions (several points per instruction where
/// the processor can), the sums a loop in point order, so the pass is the same on every processor.
template <class Scalar>
SurfacePass<Scalar> surface_pass(const RefinementPoints<Scalar>& pts,
                                 const Eigen::Matrix<Scalar, 3, 1>& c, Scalar r) {
  using Column = typename ResidualBlock<Scalar>::Column;
  using Matrix3 = Eigen::Matrix<Scalar, 3, 3>;
  Scalar cost = 0, se = 0, sa = 0;
  Scalar su[3] = {0, 0, 0}, seu[3] = {0, 0, 0};
  Scalar suu[6] = {0, 0, 0, 0, 0, 0}, swuu[6] = {0, 0, 0, 0, 0, 0};  // xx xy xz yy yz zz
  Column ux, uy, uz, w, e;
  for (Eigen::Index b = 0; b < pts.size(); b += ResidualBlock<Scalar>::capacity) {
    const Eigen::Index n = std::min<Eigen::Index>(ResidualBlock<Scalar>::capacity, pts.size() - b);
    const Column dx = pts.x.segment(b, n) - c.x();
    const Column dy = pts.y.segment(b, n) - c.y();
    const Column dz = pts.z.segment(b, n) - c.z();
    const Column dist = correctly_rounded_sqrt(dx * dx + dy * dy + dz * dz);
    e = dist - r;
    w = (dist > 0).select(dist.inverse(), Scalar(0));
    ux = dx * w;
    uy = dy * w;
    uz = dz * w;
    for (Eigen::Index i = 0; i < n; ++i) {
      const Scalar u[3] = {ux(i), uy(i), uz(i)};
      cost += e(i) * e(i);
      se += e(i);
      sa += e(i) * w(i);
      for (int k = 0; k < 3; ++k) {
        su[k] += u[k];
        seu[k] += e(i) * u[k];
      }
      const Scalar uu[6] = {u[0] * u[0], u[0] * u[1], u[0] * u[2],
                            u[1] * u[1], u[1] * u[2], u[2] * u[2]};
      for (int k = 0; k < 6; ++k) {
        suu[k] += uu[k];
        swuu[k] += w(i) * uu[k];
      }
    }
  }
  const auto symmetric = [](const Scalar* m) {
    Matrix3 out;
    out << m[0], m[1], m[2], m[1], m[3], m[4], m[2], m[4], m[5];
    return out;
  };
  SurfacePass<Scalar> out;
  out.cost = cost;
  out.g << -seu[0], -seu[1], -seu[2], -se;
  out.A.template topLeftCorner<3, 3>() = symmetric(suu);
  out.A.template topRightCorner<3, 1>() << su[0], su[1], su[2];
  out.A.template bottomLeftCorner<1, 3>() << su[0], su[1], su[2];
  out.A(3, 3) = static_cast<Scalar>(pts.size());
  out.H = out.A;
  out.H.template topLeftCorner<3, 3>() = r * symmetric(swuu) + sa * Matrix3::Identity();
  return out;
}

/// The surface fit's refinement: minimises Σ(|p − c| − r)² from (c0, r0) until a step moves
/// centre and radius by at most `step_tolerance` · r, as refine_sphere does, in fewer passes.
///
/// This cost is smooth (away from a point at the centre), so Newton's step −H⁻¹g with the exact
/// Hessian converges quadratically near the minimum: 5 to 6 iterations from the algebraic sphere
/// on the benchmark caps, where refine_sphere takes 11 to 30, each with cost passes for the steps
/// it refuses, many of them at the rounding floor. Where H is not positive definite, or Newton's
/// step is refused, the iteration takes refine_sphere's damped step −(A + λ diag A)⁻¹g instead, its
/// damping λ raised tenfold per refusal. A step is accepted when its cost is below the current
/// one plus the rounding bound n·ε·cost of a sum of n non-negative terms: a smaller difference
/// says nothing about which sphere is better, and refusing such steps would stop where the
/// rounding of the sum hid the last steps rather than at the minimum. Each trial is one pass
/// (surface_pass), whose sums the next step uses when the trial is accepted.
///
/// Both reach the one minimum of this cost from a start near it, to the tolerance; the range
/// residual is not smooth where a ray grazes the sphere, and refine_sphere's path defines its fit.
template <class Scalar>
RefinedSphere<Scalar> newton_surface_sphere(const RefinementPoints<Scalar>& pts,
                                            const Eigen::Matrix<Scalar, 3, 1>& c0, Scalar r0,
                                            const SphereFitOptions& options) {
  using Vector3 = Eigen::Matrix<Scalar, 3, 1>;
  using Vector4 = Eigen::Matrix<Scalar, 4, 1>;
  using Matrix4 = Eigen::Matrix<Scalar, 4, 4>;
  const Scalar lambda_max = Scalar(1e16);
  const Scalar step_tolerance = static_cast<Scalar>(options.step_tolerance);
  const Scalar rounding = static_cast<Scalar>(pts.size()) * std::numeric_limits<Scalar>::epsilon();
  Vector3 c = c0;
  Scalar r = r0;
  SurfacePass<Scalar> at = surface_pass(pts, c, r);
  Scalar lambda = Scalar(1e-3);
  int it = 0;
  bool converged = false;
  // True when the step was accepted and taken; sets converged instead when it is within the
  // tolerance.
  const auto take = [&](const Vector4& delta) {
    if (!delta.allFinite()) return false;
    if (delta.norm() <= step_tolerance * r) {
      converged = true;
      return false;
    }
    const Vector3 c_new = c + delta.template head<3>();
    const Scalar r_new = r + delta(3);
    if (!(r_new > 0)) return false;
    SurfacePass<Scalar> trial = surface_pass(pts, c_new, r_new);
    if (!(trial.cost <= at.cost + rounding * at.cost)) return false;
    c = c_new;
    r = r_new;
    at = trial;
    return true;
  };
  while (it < options.max_iterations && !converged) {
    ++it;
    const Eigen::LDLT<Matrix4> newton(at.H);
    bool moved = newton.info() == Eigen::Success && (newton.vectorD().array() > 0).all() &&
                 take(newton.solve(-at.g));
    while (lambda <= lambda_max && !moved && !converged) {
      Matrix4 damped = at.A;
      damped.diagonal() *= 1 + lambda;
      moved = take(damped.ldlt().solve(-at.g));
      if (moved) {
        lambda = std::max(lambda / 10, Scalar(1e-12));
      } else if (!converged) {
        lambda *= 10;
      }
    }
    if (!moved) converged = true;  // no step lowers the cost: at the minimum to precision
  }
  return {c, r, at.cost, at.A, it};
}

/// s² (JᵀJ)⁻¹, centre block. Eigenvalues of JᵀJ are floored at 1e-14 of the largest, so a nearly
/// flat cap gives a very large but finite covariance.
template <class Scalar>
Eigen::Matrix<Scalar, 3, 3> sphere_center_covariance(const Eigen::Matrix<Scalar, 4, 4>& A,
                                                     Scalar cost, std::size_t n) {
  using Vector4 = Eigen::Matrix<Scalar, 4, 1>;
  using Matrix3 = Eigen::Matrix<Scalar, 3, 3>;
  using Matrix4 = Eigen::Matrix<Scalar, 4, 4>;
  if (n <= 4) return Matrix3::Zero();
  const Scalar s2 = cost / static_cast<Scalar>(n - 4);
  const Eigen::SelfAdjointEigenSolver<Matrix4> eig(A);
  const Scalar floor = Scalar(1e-14) * eig.eigenvalues().maxCoeff();
  const Vector4 inv = eig.eigenvalues().cwiseMax(floor).cwiseInverse();
  const Matrix4 cov = s2 * eig.eigenvectors() * inv.asDiagonal() * eig.eigenvectors().transpose();
  const Matrix3 cc = cov.template topLeftCorner<3, 3>();
  return Scalar(0.5) * (cc + cc.transpose());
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
template <class Scalar>
std::vector<std::size_t> ransac_sphere_inliers(const std::vector<Eigen::Matrix<Scalar, 3, 1>>& pts,
                                               const SphereFitOptions& options) {
  using Vector3 = Eigen::Matrix<Scalar, 3, 1>;
  const std::size_t n = pts.size();
  const Scalar t = static_cast<Scalar>(options.inlier_threshold);
  const Scalar t2 = t * t;
  const Scalar tolerance = static_cast<Scalar>(options.degeneracy_tolerance);
  std::mt19937_64 engine(options.seed);
  std::vector<std::size_t> sample(4);
  std::vector<std::size_t> best;
  Scalar best_score = std::numeric_limits<Scalar>::infinity();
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
    const SphereEstimate<Scalar> s = algebraic_sphere(pts, sample, tolerance);
    if (s.status != SphereFitStatus::ok || s.radius < options.min_radius ||
        s.radius > options.max_radius) {
      continue;
    }
    Scalar score = 0;
    for (const Vector3& p : pts) {
      const Scalar e = (p - s.center).norm() - s.radius;
      score += std::min(e * e, t2);
    }
    if (!(score < best_score)) continue;
    best_score = score;
    best.clear();
    for (std::size_t i = 0; i < n; ++i) {
      const Scalar e = (pts[i] - s.center).norm() - s.radius;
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

/// The power of two fit_sphere scales points by, so that no square or sum of squares in the fit
/// overflows or underflows: 0 (the points as they are, the fit unchanged) when `largest`, their
/// largest coordinate magnitude, is 0 or within [2^(min_exponent / 4), 2^(max_exponent / 4)]
/// (double: about 1.7e-77 to 1.2e77 m); else the exponent that brings `largest` to [1/2, 1).
template <class Scalar>
int sphere_scale_exponent(Scalar largest) {
  using Limits = std::numeric_limits<Scalar>;
  const Scalar high = std::ldexp(Scalar(1), Limits::max_exponent / 4);
  const Scalar low = std::ldexp(Scalar(1), Limits::min_exponent / 4);
  if (largest == 0 || (largest >= low && largest <= high)) return 0;
  int exponent = 0;
  std::frexp(largest, &exponent);
  return exponent;
}

template <class Scalar>
BasicSphereFit<Scalar> fit_scaled_sphere(const std::vector<Eigen::Matrix<Scalar, 3, 1>>& pts,
                                         const SphereFitOptions& options, int exponent);

template <class Scalar>
void check_sphere_fit_input(const std::vector<Eigen::Matrix<Scalar, 3, 1>>& pts,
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

/// Fits a sphere to `pts` (see SphereFitOptions and BasicSphereFit): algebraic least squares, then
/// geometric refinement: the minimum of the surface distances by Newton's method
/// (detail::newton_surface_sphere), or, for range residuals, Levenberg–Marquardt on the surface
/// distances and then on the range residuals (detail::refine_sphere); with options.ransac, first a
/// seeded MSAC search, then the fit on its inliers, re-selecting the inliers of the refined sphere
/// until they settle.
/// Computed in the points' scalar (double, or float); a braced list of points is double.
/// Throws InvalidArgument on a non-finite point or invalid options.
///
/// Points far from the origin or very close to it (double: beyond about 1e77 or below 1e-77 in
/// some coordinate) are fitted scaled by a power of two, which is exact, so that their squares
/// neither overflow nor underflow; a sphere or covariance the scalar cannot hold then gives
/// out_of_range. An ok() fit has finite centre, radius, rms and covariance.
template <class Scalar = double>
BasicSphereFit<Scalar> fit_sphere(const std::vector<Eigen::Matrix<Scalar, 3, 1>>& pts,
                                  const SphereFitOptions& options = {}) {
  static_assert(std::is_floating_point<Scalar>::value, "fit_sphere: points of float or double");
  constexpr int max_reselections = 5;
  detail::check_sphere_fit_input(pts, options);
  Scalar largest = 0;
  for (const auto& p : pts) largest = std::max(largest, p.cwiseAbs().maxCoeff());
  if (const int exponent = detail::sphere_scale_exponent(largest); exponent != 0) {
    return detail::fit_scaled_sphere(pts, options, exponent);
  }
  std::vector<std::size_t> idx(pts.size());
  for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = i;
  BasicSphereFit<Scalar> fit;
  fit.center = detail::mean_of(pts, idx);
  if (pts.size() < 4) return fit;
  if (options.ransac) {
    idx = detail::ransac_sphere_inliers(pts, options);
    if (idx.size() < 4) {
      fit.status = SphereFitStatus::no_consensus;
      return fit;
    }
  }
  const Scalar tolerance = static_cast<Scalar>(options.degeneracy_tolerance);
  const Scalar t = static_cast<Scalar>(options.inlier_threshold);
  detail::RefinementPoints<Scalar> used;
  detail::RefinedSphere<Scalar> refined{};
  for (int round = 0;; ++round) {
    const detail::SphereEstimate<Scalar> start = detail::algebraic_sphere(pts, idx, tolerance);
    if (start.status != SphereFitStatus::ok) {
      fit.status = start.status;
      return fit;
    }
    used.assign(pts, idx, options.residual);
    if (options.residual == SphereResidual::surface) {
      // A re-selection round starts from the previous round's sphere, the minimum of nearly the
      // same sum; both starts reach the one minimum of this round's sum.
      const bool warm = round > 0 && options.max_iterations > 0;
      refined = detail::newton_surface_sphere(used, warm ? refined.center : start.center,
                                              warm ? refined.radius : start.radius, options);
    } else {
      refined =
          detail::refine_sphere<SphereResidual::surface>(used, start.center, start.radius, options);
      const int surface_iterations = refined.iterations;
      refined = detail::refine_sphere<SphereResidual::range>(used, refined.center, refined.radius,
                                                             options);
      refined.iterations += surface_iterations;
    }
    std::vector<std::size_t> reselected;
    if (options.ransac) {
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
      fit.rms = std::sqrt(refined.cost / static_cast<Scalar>(idx.size()));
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

namespace detail {

/// fit_sphere of the points scaled by 2^-exponent, the lengths of the result and of the options
/// scaled to match.
template <class Scalar>
BasicSphereFit<Scalar> fit_scaled_sphere(const std::vector<Eigen::Matrix<Scalar, 3, 1>>& pts,
                                         const SphereFitOptions& options, int exponent) {
  std::vector<Eigen::Matrix<Scalar, 3, 1>> scaled(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    scaled[i] = pts[i].unaryExpr([exponent](Scalar x) { return std::ldexp(x, -exponent); });
  }
  SphereFitOptions o = options;
  o.inlier_threshold = std::ldexp(options.inlier_threshold, -exponent);
  o.min_radius = std::ldexp(options.min_radius, -exponent);
  o.max_radius = std::ldexp(options.max_radius, -exponent);
  BasicSphereFit<Scalar> fit = fit_sphere(scaled, o);
  const auto unscale = [](Scalar x, int e) { return std::ldexp(x, e); };
  fit.center = fit.center.unaryExpr([&](Scalar x) { return unscale(x, exponent); });
  fit.radius = unscale(fit.radius, exponent);
  fit.rms = unscale(fit.rms, exponent);
  fit.center_cov = fit.center_cov.unaryExpr([&](Scalar x) { return unscale(x, 2 * exponent); });
  if (fit.ok() && !(fit.center.allFinite() && std::isfinite(fit.radius) && std::isfinite(fit.rms) &&
                    fit.center_cov.allFinite())) {
    fit.status = SphereFitStatus::out_of_range;
    std::vector<std::size_t> all(pts.size());
    for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
    fit.center = mean_of(scaled, all).unaryExpr([&](Scalar x) { return unscale(x, exponent); });
    fit.radius = 0;
    fit.rms = 0;
    fit.center_cov.setZero();
    fit.inliers.clear();
  }
  return fit;
}

}  // namespace detail
}  // namespace agrimot
