#pragma once
/// \file
/// Algorithm 1 of the paper: a frame's 2D detections (box, mask, score, class) lifted to 3D
/// detections in the robot frame, with the position's covariance, filtered by the ROI of eq. (1).

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "agrimot/core/error.hpp"
#include "agrimot/core/gaussian.hpp"
#include "agrimot/core/rigid_transform.hpp"
#include "agrimot/core/validation.hpp"
#include "agrimot/perception/detection2d.hpp"
#include "agrimot/perception/point_cloud.hpp"
#include "agrimot/perception/roi.hpp"
#include "agrimot/perception/sensor_model.hpp"
#include "agrimot/perception/sphere_fit.hpp"
#include "agrimot/track/detection.hpp"

namespace agrimot {

/// How lift gives each detection its measurement covariance.
enum class CovarianceModel : std::uint8_t {
  fixed,   ///< LiftConfig::fixed_covariance in the camera frame, whatever the measurement
  sensor,  ///< the depth-camera noise model plus the fit's (or the centroid's) own uncertainty
};

/// What became of one input detection.
enum class LiftStatus : std::uint8_t {
  sphere,       ///< kept; position from a valid sphere fit
  centroid,     ///< kept; sphere fit not valid (NSF), position from the points' centroid
  no_points,    ///< dropped: no valid cloud point under the mask (RD)
  outside_roi,  ///< dropped: lifted (sphere or centroid) but outside the ROI
};

/// A frame's (or, summed with +=, several frames') detection counts, as in Table 2 of the paper.
/// non_valid_sphere counts centroid fallbacks whether or not they then fall inside the ROI.
struct LiftCounts {
  std::size_t in = 0;                ///< 2D detections handed in
  std::size_t rejected = 0;          ///< RD: no valid cloud point under the mask
  std::size_t non_valid_sphere = 0;  ///< NSF: sphere fit not valid, centroid used instead
  std::size_t outside_roi = 0;       ///< lifted but outside the ROI

  /// Detections returned.
  std::size_t out() const noexcept { return in - rejected - outside_roi; }

  /// Adds another frame's counts.
  LiftCounts& operator+=(const LiftCounts& o) noexcept {
    in += o.in;
    rejected += o.rejected;
    non_valid_sphere += o.non_valid_sphere;
    outside_roi += o.outside_roi;
    return *this;
  }
};

/// Settings of lift. Default-constructed it is the recommended preset; see docs/perception.md.
struct LiftConfig {
  /// A sphere fit is valid only with radius_min ≤ r ≤ radius_max (paper: ρmin = 1 cm, ρmax = 5 cm).
  double radius_min = 0.01;
  /// See radius_min.
  double radius_max = 0.05;
  /// Sphere fitting. Its RANSAC radius bounds are separate from radius_min and radius_max: when
  /// changing those, set fit = recommended_fit(new_min, new_max) too.
  SphereFitOptions fit = recommended_fit(0.01, 0.05);
  /// The sphere is fitted to at most this many of a detection's points, taken evenly from all of
  /// them (0: every point). A tomato close to the camera covers ten thousand pixels; a thousand
  /// points fix its centre to well within the sensor noise at a tenth of the fitting time.
  std::size_t max_fit_points = 1000;
  /// How each detection gets its measurement covariance.
  CovarianceModel covariance = CovarianceModel::sensor;
  /// Camera-frame covariance (m²) of every detection under CovarianceModel::fixed.
  Eigen::Matrix3d fixed_covariance = 0.01 * Eigen::Matrix3d::Identity();
  /// Depth-camera noise under CovarianceModel::sensor.
  DepthNoiseModel noise = DepthNoiseModel::l515();
  /// The centroid of the visible cap lies in front of the centre: the fallback moves it back along
  /// the view ray by centroid_offset_factor · r̂ (r̂ estimated from the points' spread); 0 keeps the
  /// plain mean (paper). 2/3 is the offset of a hemisphere sampled uniformly in the image.
  double centroid_offset_factor = 2.0 / 3.0;
  /// Under CovarianceModel::sensor the fallback adds (centroid_sigma_factor · r̂)² I.
  double centroid_sigma_factor = 0.5;
  /// Detections whose robot-frame position lies outside are dropped (paper: eq. 1).
  Roid roi = Roid::paper();

  /// RANSAC (candidate radii in [radius_min, radius_max], 5 mm inlier threshold), then range
  /// residuals: the fit for an organized depth cloud (docs/perception.md).
  static SphereFitOptions recommended_fit(double radius_min, double radius_max) {
    SphereFitOptions o;
    o.residual = SphereResidual::range;
    o.ransac = true;
    o.inlier_threshold = 0.005;
    o.min_radius = radius_min;
    o.max_radius = radius_max;
    return o;
  }

  /// Sensor-model covariances, RANSAC and range-residual fit, centroid offset correction.
  static LiftConfig recommended() { return LiftConfig{}; }

  /// The paper as published, plus what its authors' public tracker does where the paper is
  /// silent: least-squares fit (algebraic, then surface distances), plain centroid, fixed
  /// R = 0.01 I m² for every detection.
  static LiftConfig paper() {
    LiftConfig c;
    c.fit = SphereFitOptions{};
    c.max_fit_points = 0;
    c.covariance = CovarianceModel::fixed;
    c.centroid_offset_factor = 0;
    return c;
  }

  /// Throws InvalidArgument when a setting is out of its domain.
  void check() const {
    if (!(radius_min > 0) || !(radius_max >= radius_min) || !std::isfinite(radius_max)) {
      throw InvalidArgument("LiftConfig: need 0 < radius_min <= radius_max < inf");
    }
    if (covariance == CovarianceModel::fixed) {
      validate(Gaussian3d{Eigen::Vector3d::Zero(), fixed_covariance}, "LiftConfig fixed");
    }
    noise.check();
    require_non_negative(centroid_offset_factor, "LiftConfig centroid_offset_factor");
    require_non_negative(centroid_sigma_factor, "LiftConfig centroid_sigma_factor");
    roi.check();
  }
};

/// Output of lift for one frame.
struct LiftResult {
  /// The kept detections, robot frame, in input order.
  std::vector<Detection3d> detections;
  /// detections[k] came from input detection input_index[k].
  std::vector<std::size_t> input_index;
  /// One entry per input detection.
  std::vector<LiftStatus> status;
  /// The frame's counts (Table 2).
  LiftCounts counts;
};

namespace detail {

/// Throws InvalidArgument unless T is finite with an orthonormal, right-handed rotation (1e-6).
template <class Scalar, int Mode, int Options>
void check_pose(const Eigen::Transform<Scalar, 3, Mode, Options>& T) {
  using Matrix3 = Eigen::Matrix<Scalar, 3, 3>;
  require_finite(T.matrix(), "lift: T_rob_cam");
  const Matrix3 R = T.linear();
  const Scalar off = (R.transpose() * R - Matrix3::Identity()).cwiseAbs().maxCoeff();
  if (off > 1e-6 || R.determinant() < 0) {
    throw InvalidArgument("lift: T_rob_cam's rotation is not orthonormal and right-handed");
  }
}

template <class Scalar, class CloudScalar>
void check_detection(const ImageDetection<Scalar>& d, const PointCloudView<CloudScalar>& cloud,
                     std::size_t j) {
  const std::string what = "lift: detection " + std::to_string(j);
  if (d.mask.frame_height() != cloud.height() || d.mask.frame_width() != cloud.width()) {
    throw InvalidArgument(what + ": mask frame is " + std::to_string(d.mask.frame_width()) + " x " +
                          std::to_string(d.mask.frame_height()) + ", the cloud " +
                          std::to_string(cloud.width()) + " x " + std::to_string(cloud.height()));
  }
  if (!std::isfinite(d.score) || !std::isfinite(d.box.x) || !std::isfinite(d.box.y) ||
      !std::isfinite(d.box.w) || !std::isfinite(d.box.h)) {
    throw InvalidArgument(what + ": score and box must be finite");
  }
}

/// The valid cloud points (camera frame) under the mask, appended to `out` after clearing it.
template <class CloudScalar>
void masked_points(const Mask& mask, const PointCloudView<CloudScalar>& cloud,
                   std::vector<Eigen::Vector3d>& out) {
  out.clear();
  const Box<int>& r = mask.region();
  for (int row = r.y; row < r.y + r.h; ++row) {
    for (int col = r.x; col < r.x + r.w; ++col) {
      if (!mask(row, col)) continue;
      const auto p = cloud.point(row, col);
      if (PointCloudView<CloudScalar>::is_valid(p)) out.push_back(p.template cast<double>());
    }
  }
}

/// A sphere fit is valid when it converged, ρmin ≤ r ≤ ρmax, and, along the view ray u through
/// the points' mean m, the centre lies behind the visible surface (u·c > u·m) and at most ρmax
/// behind the farthest point (u·c ≤ max u·p + ρmax).
inline bool plausible_sphere(const SphereFit& fit, const std::vector<Eigen::Vector3d>& pts,
                             const Eigen::Vector3d& mean, const LiftConfig& config) {
  if (!fit.ok() || fit.radius < config.radius_min || fit.radius > config.radius_max) return false;
  const Eigen::Vector3d u = mean.normalized();
  double t_max = 0;
  for (const Eigen::Vector3d& p : pts) t_max = std::max(t_max, u.dot(p));
  const double t_center = u.dot(fit.center);
  return t_center > u.dot(mean) && t_center <= t_max + config.radius_max;
}

/// Radius estimate from the points' spread across the view ray u through their mean m: for a
/// hemisphere sampled uniformly in the image (uniformly over its silhouette disc), the mean
/// squared distance from the ray is r²/2. Clamped to [radius_min, radius_max].
inline double spread_radius(const std::vector<Eigen::Vector3d>& pts, const Eigen::Vector3d& mean,
                            const Eigen::Vector3d& u, const LiftConfig& config) {
  double sum = 0;
  for (const Eigen::Vector3d& p : pts) {
    const Eigen::Vector3d q = p - mean;
    sum += (q - u.dot(q) * u).squaredNorm();
  }
  const double r = std::sqrt(2 * sum / static_cast<double>(pts.size()));
  return std::min(std::max(r, config.radius_min), config.radius_max);
}

inline Eigen::Vector3d mean_of_points(const std::vector<Eigen::Vector3d>& pts) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : pts) sum += p;
  return sum / static_cast<double>(pts.size());
}

struct CameraPosition {
  Gaussian3d position;
  double radius;
  PositionSource source;
};

/// Every point when there are at most `limit` (or limit is 0), else `limit` of them evenly
/// spaced through the list, the first included.
template <class Point>
std::vector<Point> evenly_thinned(const std::vector<Point>& pts, std::size_t limit) {
  if (limit == 0 || pts.size() <= limit) return pts;
  std::vector<Point> kept;
  kept.reserve(limit);
  for (std::size_t k = 0; k < limit; ++k) kept.push_back(pts[k * pts.size() / limit]);
  return kept;
}

/// Sphere centre when the fit is valid, else the (offset-corrected) centroid; with covariance.
/// Point is lift's Eigen::Vector3d: a template, so that the sphere fit is compiled only by the
/// translation units that instantiate lift.
template <class Point>
CameraPosition locate(const std::vector<Point>& pts, const LiftConfig& config) {
  const Eigen::Vector3d mean = mean_of_points(pts);
  const SphereFit fit = pts.size() > config.max_fit_points && config.max_fit_points > 0
                            ? fit_sphere(evenly_thinned(pts, config.max_fit_points), config.fit)
                            : fit_sphere(pts, config.fit);
  const bool fixed = config.covariance == CovarianceModel::fixed;
  if (plausible_sphere(fit, pts, mean, config)) {
    const Eigen::Matrix3d cov =
        fixed ? config.fixed_covariance
              : Eigen::Matrix3d(config.noise.covariance(fit.center) + fit.center_cov);
    return {Gaussian3d{fit.center, cov}, fit.radius, PositionSource::sphere};
  }
  const Eigen::Vector3d u = mean.normalized();
  const double r_hat = spread_radius(pts, mean, u, config);
  const Eigen::Vector3d centre = mean + config.centroid_offset_factor * r_hat * u;
  const double s = config.centroid_sigma_factor * r_hat;
  const Eigen::Matrix3d cov =
      fixed
          ? config.fixed_covariance
          : Eigen::Matrix3d(config.noise.covariance(centre) + s * s * Eigen::Matrix3d::Identity());
  return {Gaussian3d{centre, cov}, 0, PositionSource::centroid};
}

}  // namespace detail

/// Algorithm 1 for one frame. For each detection: the valid points of `cloud` (camera frame,
/// metres) under its mask; none → dropped (RD). Otherwise a sphere fit; valid (see
/// detail::plausible_sphere) → its centre, else the centroid (NSF). The position and its
/// covariance (config.covariance) are taken from the camera to the robot frame with T_rob_cam,
/// and detections outside config.roi are dropped. Throws InvalidArgument on a mask whose frame
/// is not the cloud's size, a non-finite score or box, a T_rob_cam that is not finite and rigid,
/// or an invalid config; non-finite cloud points are missing depth, never an error.
template <class Scalar, class CloudScalar>
LiftResult lift(const std::vector<ImageDetection<Scalar>>& detections,
                const PointCloudView<CloudScalar>& cloud, const Eigen::Isometry3d& T_rob_cam,
                const LiftConfig& config = LiftConfig::recommended()) {
  config.check();
  detail::check_pose(T_rob_cam);
  for (std::size_t j = 0; j < detections.size(); ++j) {
    detail::check_detection(detections[j], cloud, j);
  }
  LiftResult result;
  result.status.reserve(detections.size());
  std::vector<Eigen::Vector3d> points;
  for (std::size_t j = 0; j < detections.size(); ++j) {
    const ImageDetection<Scalar>& d = detections[j];
    ++result.counts.in;
    detail::masked_points(d.mask, cloud, points);
    if (points.empty()) {
      ++result.counts.rejected;
      result.status.push_back(LiftStatus::no_points);
      continue;
    }
    const detail::CameraPosition cam = detail::locate(points, config);
    if (cam.source == PositionSource::centroid) ++result.counts.non_valid_sphere;
    const Gaussian3d rob = transform(T_rob_cam, cam.position);
    if (!config.roi.contains(rob.mean)) {
      ++result.counts.outside_roi;
      result.status.push_back(LiftStatus::outside_roi);
      continue;
    }
    Detection3d out;
    out.position = rob;
    out.label = d.label;
    out.box = Boxd{static_cast<double>(d.box.x), static_cast<double>(d.box.y),
                   static_cast<double>(d.box.w), static_cast<double>(d.box.h)};
    out.score = static_cast<double>(d.score);
    out.radius = cam.radius;
    out.source = cam.source;
    result.detections.push_back(out);
    result.input_index.push_back(j);
    result.status.push_back(cam.source == PositionSource::sphere ? LiftStatus::sphere
                                                                 : LiftStatus::centroid);
  }
  return result;
}

/// lift on an owning cloud.
template <class Scalar, class CloudScalar>
LiftResult lift(const std::vector<ImageDetection<Scalar>>& detections,
                const PointCloud<CloudScalar>& cloud, const Eigen::Isometry3d& T_rob_cam,
                const LiftConfig& config = LiftConfig::recommended()) {
  return lift(detections, cloud.view(), T_rob_cam, config);
}

}  // namespace agrimot
