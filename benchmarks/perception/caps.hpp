#pragma once
// Synthetic visible caps for the sphere-fit benchmarks (docs/performance.md): a tomato of radius
// 2–4 cm at 0.6–1.2 m from a camera at the origin, seen through pixel rays spread uniformly over
// its silhouette, each ray's range perturbed by the L515 range noise; a share of the rays hit a
// leaf 1–8 cm in front of the fruit instead.

#include <agrimot/perception/sensor_model.hpp>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace agrimot::bench {

/// One fruit's points and the sphere they were drawn from.
struct Cap {
  Eigen::Vector3d center;
  double radius = 0;
  std::vector<Eigen::Vector3d> points;
};

/// `count` caps of `points` points each, `outlier_share` of them leaf points, from `seed`.
inline std::vector<Cap> make_caps(int count, int points, double outlier_share, std::uint64_t seed) {
  constexpr double pi = 3.14159265358979323846;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  const DepthNoiseModel noise = DepthNoiseModel::l515();
  std::vector<Cap> caps;
  for (int k = 0; k < count; ++k) {
    Cap cap;
    cap.radius = 0.02 + 0.02 * unit(rng);
    const double distance = 0.6 + 0.6 * unit(rng);
    const double off_axis = 0.4 * unit(rng);  // up to 23° from the optical axis
    const double turn = 2 * pi * unit(rng);
    const Eigen::Vector3d axis(std::sin(off_axis) * std::cos(turn),
                               std::sin(off_axis) * std::sin(turn), std::cos(off_axis));
    cap.center = distance * axis;
    const Eigen::Vector3d e1 = axis.unitOrthogonal();
    const Eigen::Vector3d e2 = axis.cross(e1);
    const double tan_silhouette =
        cap.radius / std::sqrt(distance * distance - cap.radius * cap.radius);
    const auto leaves = static_cast<int>(std::lround(outlier_share * points));
    for (int i = 0; i < points; ++i) {
      const double rho = 0.999 * tan_silhouette * std::sqrt(unit(rng));
      const double phi = 2 * pi * unit(rng);
      const Eigen::Vector3d v =
          (axis + rho * std::cos(phi) * e1 + rho * std::sin(phi) * e2).normalized();
      const double s = v.dot(cap.center);
      double range = s - std::sqrt(cap.radius * cap.radius - distance * distance + s * s);
      if (i < leaves) range -= 0.01 + 0.07 * unit(rng);
      range += noise.range_sigma(range) * gauss(rng);
      cap.points.push_back(range * v);
    }
    caps.push_back(std::move(cap));
  }
  return caps;
}

/// The benchmarks' two sets of 200 caps: 2,000 points with 15 % leaf points (points = 2000), or
/// 500 clean points (any other value).
inline const std::vector<Cap>& benchmark_caps(long points) {
  static const std::vector<Cap> leafy = make_caps(200, 2000, 0.15, 11);
  static const std::vector<Cap> clean = make_caps(200, 500, 0.0, 12);
  return points == 2000 ? leafy : clean;
}

}  // namespace agrimot::bench
