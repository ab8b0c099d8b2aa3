#pragma once
/// \file
/// The algebraic sphere fit through OpenCV's SVD solver: the least-squares solution of
/// |p|² = 2 pᵀc + d for the centre c and d = r² − |c|², solved by cv::solve(DECOMP_SVD). It is
/// the same problem agrimot::fit_sphere solves in closed form before its geometric refinement,
/// so the two agree to rounding with refinement off — an independent check of the core.

#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "agrimot/core/error.hpp"

namespace agrimot::opencv {

/// Result of fit_sphere_svd; when ok is false, centre and radius are zero.
struct AlgebraicSphere {
  bool ok = false;  ///< false for fewer than 4 points or coplanar / collinear points
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  double radius = 0;
  double rms = 0;  ///< root mean square of the points' distances to the sphere's surface
};

/// Fits a sphere to `pts` algebraically with cv::solve(DECOMP_SVD). The points are centred on
/// their mean and scaled to unit rms distance first, so the 4-column system is well conditioned;
/// it is rank-deficient (ok = false) when the smallest singular value falls below
/// `rank_tolerance` times the largest. Throws InvalidArgument for a non-finite point.
inline AlgebraicSphere fit_sphere_svd(const std::vector<Eigen::Vector3d>& pts,
                                      double rank_tolerance = 1e-10) {
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (!pts[i].allFinite()) {
      throw InvalidArgument("fit_sphere_svd: point " + std::to_string(i) + " is not finite");
    }
  }
  AlgebraicSphere fit;
  if (pts.size() < 4) return fit;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : pts) mean += p;
  mean /= static_cast<double>(pts.size());
  double ss = 0;
  for (const auto& p : pts) ss += (p - mean).squaredNorm();
  const double scale = std::sqrt(ss / static_cast<double>(pts.size()));
  if (!(scale > 0)) return fit;

  const int n = static_cast<int>(pts.size());
  cv::Mat A(n, 4, CV_64F);
  cv::Mat b(n, 1, CV_64F);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d u = (pts[static_cast<std::size_t>(i)] - mean) / scale;
    double* row = A.ptr<double>(i);
    row[0] = 2 * u.x();
    row[1] = 2 * u.y();
    row[2] = 2 * u.z();
    row[3] = 1;
    b.at<double>(i) = u.squaredNorm();
  }
  cv::Mat singular;
  cv::SVD::compute(A, singular, cv::SVD::NO_UV);
  if (singular.at<double>(3) <= rank_tolerance * singular.at<double>(0)) return fit;
  cv::Mat x;
  if (!cv::solve(A, b, x, cv::DECOMP_SVD)) return fit;

  const Eigen::Vector3d c(x.at<double>(0), x.at<double>(1), x.at<double>(2));
  const double r2 = x.at<double>(3) + c.squaredNorm();
  if (!(r2 > 0)) return fit;
  fit.ok = true;
  fit.center = mean + scale * c;
  fit.radius = scale * std::sqrt(r2);
  double sum = 0;
  for (const auto& p : pts) {
    const double e = (p - fit.center).norm() - fit.radius;
    sum += e * e;
  }
  fit.rms = std::sqrt(sum / static_cast<double>(pts.size()));
  return fit;
}

}  // namespace agrimot::opencv
