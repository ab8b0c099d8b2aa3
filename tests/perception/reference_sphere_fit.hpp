#pragma once
// The sphere fit of agrimot::fit_sphere written for clarity alone: every residual, its gradient
// and every sum computed point by point in one loop, through the inlier indices, nothing
// precomputed, cost and Gauss–Newton matrix in separate passes. Tests compare fit_sphere's
// column-wise passes with it.

#include <agrimot/perception/sphere_fit.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <random>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Eigenvalues>

namespace agrimot::test {

template <class Scalar>
class ReferenceSphereFit {
 public:
  using Vector3 = Eigen::Matrix<Scalar, 3, 1>;
  using Vector4 = Eigen::Matrix<Scalar, 4, 1>;
  using Matrix3 = Eigen::Matrix<Scalar, 3, 3>;
  using Matrix4 = Eigen::Matrix<Scalar, 4, 4>;
  using Points = std::vector<Vector3>;
  using Indices = std::vector<std::size_t>;

  ReferenceSphereFit(const Points& pts, const SphereFitOptions& o) : pts_(pts), o_(o) {}

  /// The fit as fit_sphere defines it (input assumed valid).
  BasicSphereFit<Scalar> fit() const {
    BasicSphereFit<Scalar> fit;
    Indices idx(pts_.size());
    for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = i;
    fit.center = mean(idx);
    if (pts_.size() < 4) return fit;
    if (o_.ransac) {
      idx = ransac();
      if (idx.size() < 4) {
        fit.status = SphereFitStatus::no_consensus;
        return fit;
      }
    }
    for (int round = 0;; ++round) {
      Vector3 c;
      Scalar r = 0;
      const SphereFitStatus status = algebraic(idx, c, r);
      if (status != SphereFitStatus::ok) {
        fit.status = status;
        return fit;
      }
      Scalar cost = 0;
      Matrix4 A;
      int iterations = refine(idx, SphereResidual::surface, c, r, cost, A);
      if (o_.residual == SphereResidual::range) {
        iterations += refine(idx, SphereResidual::range, c, r, cost, A);
      }
      Indices reselected;
      for (std::size_t i = 0; o_.ransac && i < pts_.size(); ++i) {
        if (std::abs((pts_[i] - c).norm() - r) <= Scalar(o_.inlier_threshold)) {
          reselected.push_back(i);
        }
      }
      if (!o_.ransac || reselected == idx || round == 5) {
        fit.status = SphereFitStatus::ok;
        fit.center = c;
        fit.radius = r;
        fit.rms = std::sqrt(cost / static_cast<Scalar>(idx.size()));
        fit.center_cov = covariance(A, cost, idx.size());
        fit.iterations = iterations;
        fit.inliers = idx;
        return fit;
      }
      if (reselected.size() < 4) {
        fit.status = SphereFitStatus::no_consensus;
        return fit;
      }
      idx = reselected;
    }
  }

 private:
  Vector3 mean(const Indices& idx) const {
    Vector3 sum = Vector3::Zero();
    for (std::size_t i : idx) sum += pts_[i];
    return idx.empty() ? sum : Vector3(sum / static_cast<Scalar>(idx.size()));
  }

  SphereFitStatus algebraic(const Indices& idx, Vector3& c, Scalar& r) const {
    const Scalar n = static_cast<Scalar>(idx.size());
    const Vector3 m = mean(idx);
    Scalar ss = 0;
    for (std::size_t i : idx) ss += (pts_[i] - m).squaredNorm();
    const Scalar s = std::sqrt(ss / n);
    if (!(s > 0)) return SphereFitStatus::collinear;
    Matrix3 M = Matrix3::Zero();
    Vector3 g = Vector3::Zero();
    for (std::size_t i : idx) {
      const Vector3 u = (pts_[i] - m) / s;
      M.noalias() += u * u.transpose();
      g += u * u.squaredNorm();
    }
    M /= n;
    g /= 2 * n;
    const Eigen::SelfAdjointEigenSolver<Matrix3> eig(M);
    const Vector3& lambda = eig.eigenvalues();
    const Scalar tolerance = static_cast<Scalar>(o_.degeneracy_tolerance);
    if (lambda(1) <= tolerance * lambda(2)) return SphereFitStatus::collinear;
    if (lambda(0) <= tolerance * lambda(2)) return SphereFitStatus::coplanar;
    const Vector3 u =
        eig.eigenvectors() * (eig.eigenvectors().transpose() * g).cwiseQuotient(lambda);
    c = m + s * u;
    r = s * std::sqrt(1 + u.squaredNorm());
    return SphereFitStatus::ok;
  }

  static Scalar residual(const Vector3& p, const Vector3& c, Scalar r, SphereResidual kind,
                         Vector4& j) {
    // |d|² and v·c summed x, y, z from the left, as fit_sphere documents (Eigen's own order for
    // 3-vectors depends on the scalar and the vector instructions).
    if (kind == SphereResidual::surface) {
      const Vector3 d = p - c;
      const Scalar dist = std::sqrt(d.x() * d.x() + d.y() * d.y() + d.z() * d.z());
      j << (dist > 0 ? Vector3(-d / dist) : Vector3::Zero()), Scalar(-1);
      return dist - r;
    }
    const Scalar range = p.norm();
    const Vector3 v = p / range;
    const Scalar s = v.x() * c.x() + v.y() * c.y() + v.z() * c.z();
    const Scalar D = r * r - c.squaredNorm() + s * s;
    const Scalar q = std::sqrt(std::abs(D));
    const Scalar sign = D >= 0 ? Scalar(1) : (range >= s ? Scalar(-1) : Scalar(1));
    const Scalar q_safe = std::max(q, Scalar(1e-12) * r);
    j << -v + sign * (s * v - c) / q_safe, sign * r / q_safe;
    return D >= 0 ? range - s + q : range - s - sign * q;
  }

  Scalar cost_at(const Indices& idx, const Vector3& c, Scalar r, SphereResidual kind) const {
    Scalar sum = 0;
    Vector4 j;
    for (std::size_t i : idx) {
      const Scalar e = residual(pts_[i], c, r, kind, j);
      sum += e * e;
    }
    return sum;
  }

  void normal_equations(const Indices& idx, const Vector3& c, Scalar r, SphereResidual kind,
                        Matrix4& A, Vector4& g) const {
    A.setZero();
    g.setZero();
    Vector4 j;
    for (std::size_t i : idx) {
      const Scalar e = residual(pts_[i], c, r, kind, j);
      A.noalias() += j * j.transpose();
      g += e * j;
    }
  }

  /// Levenberg–Marquardt from (c, r), which it updates; returns the iterations.
  int refine(const Indices& idx, SphereResidual kind, Vector3& c, Scalar& r, Scalar& cost_out,
             Matrix4& A) const {
    const Scalar tolerance = static_cast<Scalar>(o_.step_tolerance);
    Scalar f = cost_at(idx, c, r, kind);
    Scalar lambda = Scalar(1e-3);
    Vector4 g;
    int it = 0;
    bool converged = false;
    while (it < o_.max_iterations && !converged) {
      ++it;
      normal_equations(idx, c, r, kind, A, g);
      bool moved = false;
      while (lambda <= Scalar(1e16) && !moved && !converged) {
        Matrix4 damped = A;
        damped.diagonal() *= 1 + lambda;
        const Vector4 delta = damped.ldlt().solve(-g);
        if (!delta.allFinite()) {
          lambda *= 10;
        } else if (delta.norm() <= tolerance * r) {
          converged = true;
        } else {
          const Vector3 c_new = c + delta.template head<3>();
          const Scalar r_new = r + delta(3);
          const Scalar f_new = r_new > 0 ? cost_at(idx, c_new, r_new, kind)
                                         : std::numeric_limits<Scalar>::infinity();
          if (f_new < f) {
            c = c_new;
            r = r_new;
            f = f_new;
            lambda = std::max(lambda / 10, Scalar(1e-12));
            moved = true;
          } else {
            lambda *= 10;
          }
        }
      }
      if (!moved) converged = true;
    }
    normal_equations(idx, c, r, kind, A, g);
    cost_out = f;
    return it;
  }

  static Matrix3 covariance(const Matrix4& A, Scalar cost, std::size_t n) {
    if (n <= 4) return Matrix3::Zero();
    const Scalar s2 = cost / static_cast<Scalar>(n - 4);
    const Eigen::SelfAdjointEigenSolver<Matrix4> eig(A);
    const Scalar floor = Scalar(1e-14) * eig.eigenvalues().maxCoeff();
    const Vector4 inv = eig.eigenvalues().cwiseMax(floor).cwiseInverse();
    const Matrix4 cov = s2 * eig.eigenvectors() * inv.asDiagonal() * eig.eigenvectors().transpose();
    const Matrix3 cc = cov.template topLeftCorner<3, 3>();
    return Scalar(0.5) * (cc + cc.transpose());
  }

  /// Seeded MSAC, drawing indices as fit_sphere documents.
  Indices ransac() const {
    const std::size_t n = pts_.size();
    const Scalar t2 = Scalar(o_.inlier_threshold) * Scalar(o_.inlier_threshold);
    std::mt19937_64 engine(o_.seed);
    Indices best;
    Scalar best_score = std::numeric_limits<Scalar>::infinity();
    long needed = o_.ransac_max_samples;
    for (long drawn = 0; drawn < needed; ++drawn) {
      Indices sample;
      while (sample.size() < 4) {
        const std::size_t k = draw(engine, n);
        if (std::find(sample.begin(), sample.end(), k) == sample.end()) sample.push_back(k);
      }
      Vector3 c;
      Scalar r = 0;
      if (algebraic(sample, c, r) != SphereFitStatus::ok || r < Scalar(o_.min_radius) ||
          r > Scalar(o_.max_radius)) {
        continue;
      }
      Scalar score = 0;
      Indices inliers;
      for (std::size_t i = 0; i < n; ++i) {
        const Scalar e = (pts_[i] - c).norm() - r;
        score += std::min(e * e, t2);
        if (e * e <= t2) inliers.push_back(i);
      }
      if (!(score < best_score)) continue;
      best_score = score;
      best = inliers;
      const double w = static_cast<double>(best.size()) / static_cast<double>(n);
      const double miss = std::log1p(-w * w * w * w);
      if (miss == 0) continue;
      const double want = std::ceil(std::log1p(-o_.ransac_confidence) / miss);
      if (want < static_cast<double>(needed)) needed = static_cast<long>(std::max(want, 1.0));
    }
    return best;
  }

  static std::size_t draw(std::mt19937_64& engine, std::size_t n) {
    const std::uint64_t bound = n;
    const std::uint64_t reject_below = (0 - bound) % bound;
    std::uint64_t x = engine();
    while (x < reject_below) x = engine();
    return static_cast<std::size_t>(x % bound);
  }

  const Points& pts_;
  SphereFitOptions o_;
};

}  // namespace agrimot::test
