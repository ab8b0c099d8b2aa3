#pragma once
// Analytic test geometry: caps of spheres seen from a camera at the origin, and organized clouds
// rendered by ray–sphere intersection through a pinhole camera.

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "agrimot/perception/mask.hpp"
#include "agrimot/perception/point_cloud.hpp"

namespace agrimot_test {

constexpr double pi = 3.14159265358979323846;

/// Direction of a sampled point's noise: along its view ray (time-of-flight range noise) or along
/// the sphere's normal (what the geometric fit's own error model assumes).
enum class Noise { along_ray, along_normal };

/// `n` points spread uniformly over the part of the sphere (c, r) that a camera at the origin
/// sees, restricted to the fraction `fraction` (by area) of that visible cap around its axis.
/// A point c + r·n is visible when its normal n points to the camera side of the tangent cone:
/// n·a > r/|c| with a = −c/|c|; a cap of half-angle α around a has area ∝ 1 − cos α, so the
/// requested fraction has cos α = 1 − fraction·(1 − r/|c|). Each point is then displaced by
/// Gaussian noise of standard deviation `sigma` in the given direction.
inline std::vector<Eigen::Vector3d> sample_cap(const Eigen::Vector3d& c, double r, double fraction,
                                               int n, double sigma, std::mt19937_64& rng,
                                               Noise direction = Noise::along_ray) {
  const Eigen::Vector3d a = -c.normalized();
  const Eigen::Vector3d e1 = a.unitOrthogonal();
  const Eigen::Vector3d e2 = a.cross(e1);
  const double cos_alpha = 1 - fraction * (1 - r / c.norm());
  std::uniform_real_distribution<double> height(cos_alpha, 1);
  std::uniform_real_distribution<double> azimuth(0, 2 * pi);
  std::normal_distribution<double> noise(0, sigma);
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < n; ++i) {
    const double z = height(rng);
    const double phi = azimuth(rng);
    const double s = std::sqrt(1 - z * z);
    const Eigen::Vector3d normal = s * std::cos(phi) * e1 + s * std::sin(phi) * e2 + z * a;
    const Eigen::Vector3d p = c + r * normal;
    const Eigen::Vector3d u = direction == Noise::along_ray ? p.normalized() : normal;
    pts.push_back(p + (sigma > 0 ? noise(rng) : 0.0) * u);
  }
  return pts;
}

/// `n` points of a leaf: a disc of radius `extent` perpendicular to the view axis of c, centred on
/// that axis at distance `gap` in front of the sphere's nearest point.
inline std::vector<Eigen::Vector3d> sample_leaf(const Eigen::Vector3d& c, double r, double extent,
                                                double gap, int n, std::mt19937_64& rng) {
  const Eigen::Vector3d a = -c.normalized();
  const Eigen::Vector3d e1 = a.unitOrthogonal();
  const Eigen::Vector3d e2 = a.cross(e1);
  const Eigen::Vector3d centre = c + (r + gap) * a;
  std::uniform_real_distribution<double> unit(0, 1);
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < n; ++i) {
    const double rho = extent * std::sqrt(unit(rng));
    const double phi = 2 * pi * unit(rng);
    pts.push_back(centre + rho * std::cos(phi) * e1 + rho * std::sin(phi) * e2);
  }
  return pts;
}

struct Pinhole {
  int width = 160;
  int height = 120;
  double fx = 150;
  double fy = 150;
  double cx = 79.5;
  double cy = 59.5;
};

struct Sphere {
  Eigen::Vector3d center;
  double radius;
};

struct Scene {
  agrimot::PointCloudd cloud;
  std::vector<agrimot::Mask> masks;  // one per sphere: the pixels where it is the nearest surface
};

/// Renders the spheres into an organized cloud: each pixel's ray (u − cx)/fx, (v − cy)/fy, 1 hits
/// the nearest sphere at the smaller root t of |t d − c|² = r²; pixels that hit no sphere get the
/// plane z = background_z, or NaN (no depth) when background_z <= 0.
inline Scene render(const Pinhole& cam, const std::vector<Sphere>& spheres, double background_z) {
  Scene scene{agrimot::PointCloudd(cam.width, cam.height), {}};
  for (std::size_t k = 0; k < spheres.size(); ++k) scene.masks.emplace_back(cam.height, cam.width);
  for (int row = 0; row < cam.height; ++row) {
    for (int col = 0; col < cam.width; ++col) {
      const Eigen::Vector3d d((col - cam.cx) / cam.fx, (row - cam.cy) / cam.fy, 1);
      double best_t = std::numeric_limits<double>::infinity();
      int best = -1;
      for (std::size_t k = 0; k < spheres.size(); ++k) {
        const Eigen::Vector3d& c = spheres[k].center;
        const double qa = d.squaredNorm();
        const double qb = -2 * d.dot(c);
        const double qc = c.squaredNorm() - spheres[k].radius * spheres[k].radius;
        const double disc = qb * qb - 4 * qa * qc;
        if (disc < 0) continue;
        const double t = (-qb - std::sqrt(disc)) / (2 * qa);
        if (t > 0 && t < best_t) {
          best_t = t;
          best = static_cast<int>(k);
        }
      }
      if (best >= 0) {
        scene.cloud.set(row, col, best_t * d);
        scene.masks[static_cast<std::size_t>(best)].set(row, col, true);
      } else if (background_z > 0) {
        scene.cloud.set(row, col, background_z * d);
      }
    }
  }
  return scene;
}

}  // namespace agrimot_test
