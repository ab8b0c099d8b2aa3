#pragma once
/// \file
/// From a rendered view to the organized cloud a time-of-flight camera returns: exact points
/// within its range, or with the camera's faults — range noise along the ray (L515 model of
/// perception/sensor_model.hpp), flying pixels at depth edges, and patches without a return
/// that grow with the height of the path.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include <Eigen/Core>

#include "agrimot/core/error.hpp"
#include "agrimot/dataset/pinhole_camera.hpp"
#include "agrimot/perception/point_cloud.hpp"
#include "agrimot/perception/sensor_model.hpp"
#include "agrimot/sim/detail/random.hpp"
#include "agrimot/sim/renderer.hpp"

namespace agrimot {
namespace sim {

/// The depth camera's faults. Probabilities in [0, 1], lengths in metres, sizes in pixels.
struct SensorNoiseConfig {
  /// Range noise σ(d) = offset + slope · d along the view ray (its lateral terms are not drawn).
  DepthNoiseModel depth = DepthNoiseModel::l515();
  /// Where two 4-neighbour depths differ by more than edge_jump, each of the two pixels is a flying
  /// pixel with probability flying_probability: its depth lies uniformly between both.
  double edge_jump = 0.02;
  double flying_probability = 0.003;
  /// Discs without a return (absorbing or specular surfaces, sunlight), covering the fraction
  /// dropout_bottom of the image at the first level and dropout_top at the last, radii uniform in
  /// [dropout_radius_min, dropout_radius_max].
  double dropout_bottom = 0.01;
  double dropout_top = 0.06;
  double dropout_radius_min = 3;
  double dropout_radius_max = 15;

  void check() const {
    depth.check();
    const bool ok = edge_jump >= 0 && flying_probability >= 0 && flying_probability <= 1 &&
                    dropout_bottom >= 0 && dropout_bottom < 1 && dropout_top >= 0 &&
                    dropout_top < 1 && dropout_radius_min > 0 &&
                    dropout_radius_min <= dropout_radius_max && std::isfinite(edge_jump) &&
                    std::isfinite(dropout_radius_max);
    if (!ok) throw InvalidArgument("SensorNoiseConfig: a probability or size is out of range");
  }
};

namespace detail {

/// Sets cloud point (row, col) to the surface at depth z on the pixel's ray (x, y, 1) when its
/// range is at most max_range; with `noise`, the range gets N(0, σ(range)²) added.
inline void put_point(PointCloud<float>& cloud, int row, int col, double z, double x, double y,
                      double max_range, const DepthNoiseModel* noise, Random* rng) {
  const double range = z * std::sqrt(x * x + y * y + 1);
  if (!(range <= max_range)) return;
  double scale = z;
  if (noise != nullptr) scale *= 1 + noise->range_sigma(range) * rng->normal() / range;
  cloud.set(row, col,
            Eigen::Vector3f(static_cast<float>(scale * x), static_cast<float>(scale * y),
                            static_cast<float>(scale)));
}

/// The depth of pixel (row, col) after the flying-pixel fault, or its own depth. `far` is the
/// first of its finite 4-neighbours (up, down, left, right) whose depth differs most from its own;
/// the pixel flies, with probability p, when that difference exceeds `jump`.
///
/// Most pixels lie inside a surface, so the largest difference is found first, without `far`: a
/// pixel whose largest difference is at most `jump` keeps its depth and draws nothing, as a search
/// for `far` would find a neighbour at that same difference. Only the others search for `far`.
inline double flying_depth(const RenderedView& view, int row, int col, double jump, double p,
                           Random& rng) {
  const std::size_t i = view.index(row, col);
  const float* d = view.depth.data();
  const double z = d[i];
  const auto w = static_cast<std::size_t>(view.width);
  const bool up = row > 0;
  const bool down = row + 1 < view.height;
  const bool left = col > 0;
  const bool right = col + 1 < view.width;
  const auto difference = [&](bool inside, std::size_t j) {
    if (!inside) return 0.0;
    const double zn = d[j];
    return std::isfinite(zn) ? std::abs(zn - z) : 0.0;
  };
  const double largest = std::max(std::max(difference(up, i - w), difference(down, i + w)),
                                  std::max(difference(left, i - 1), difference(right, i + 1)));
  if (largest <= jump || !rng.bernoulli(p)) return z;
  double far = z;
  const auto consider = [&](bool inside, std::size_t j) {
    if (inside && difference(inside, j) > std::abs(far - z)) far = d[j];
  };
  consider(up, i - w);
  consider(down, i + w);
  consider(left, i - 1);
  consider(right, i + 1);
  return z + rng.uniform() * (far - z);
}

/// Clears discs of the cloud covering about `fraction` of it.
inline void drop_patches(double fraction, const SensorNoiseConfig& c, Random& rng,
                         PointCloud<float>& cloud) {
  const double r_mean = 0.5 * (c.dropout_radius_min + c.dropout_radius_max);
  const double mean_area = 3.141592653589793 * r_mean * r_mean;
  const double expected = fraction * cloud.width() * cloud.height() / mean_area;
  const int n = static_cast<int>(std::floor(expected + rng.uniform()));
  const Eigen::Vector3f nan = Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN());
  for (int k = 0; k < n; ++k) {
    const double cu = rng.uniform(0.0, cloud.width());
    const double cv = rng.uniform(0.0, cloud.height());
    const double r = rng.uniform(c.dropout_radius_min, c.dropout_radius_max);
    const int row0 = std::max(0, static_cast<int>(std::floor(cv - r)));
    const int row1 = std::min(cloud.height(), static_cast<int>(std::ceil(cv + r)));
    const int col0 = std::max(0, static_cast<int>(std::floor(cu - r)));
    const int col1 = std::min(cloud.width(), static_cast<int>(std::ceil(cu + r)));
    for (int row = row0; row < row1; ++row) {
      for (int col = col0; col < col1; ++col) {
        const double du = col + 0.5 - cu;
        const double dv = row + 0.5 - cv;
        if (du * du + dv * dv <= r * r) cloud.set(row, col, nan);
      }
    }
  }
}

}  // namespace detail

/// The exact organized cloud of a view (camera frame): each surface point within `max_range` of
/// the camera centre, NaN elsewhere.
inline PointCloud<float> exact_cloud(const RenderedView& view, const PinholeCamera& camera,
                                     double max_range) {
  PointCloud<float> cloud(view.width, view.height);
  const detail::PixelRays rays(camera);
  for (int row = 0; row < view.height; ++row) {
    for (int col = 0; col < view.width; ++col) {
      const double z = view.depth[view.index(row, col)];
      if (!std::isfinite(z)) continue;
      detail::put_point(cloud, row, col, z, rays.x[static_cast<std::size_t>(col)],
                        rays.y[static_cast<std::size_t>(row)], max_range, nullptr, nullptr);
    }
  }
  return cloud;
}

/// The cloud a real camera would return for `view`: flying pixels, range noise and dropouts as
/// `noise` describes, at `level` ∈ [0, 1] of the path (0 the first height, 1 the last). Points
/// beyond `max_range` are NaN.
inline PointCloud<float> noisy_cloud(const RenderedView& view, const PinholeCamera& camera,
                                     double max_range, const SensorNoiseConfig& noise, double level,
                                     detail::Random& rng) {
  noise.check();
  PointCloud<float> cloud(view.width, view.height);
  const detail::PixelRays rays(camera);
  for (int row = 0; row < view.height; ++row) {
    for (int col = 0; col < view.width; ++col) {
      if (!std::isfinite(view.depth[view.index(row, col)])) continue;
      const double z =
          detail::flying_depth(view, row, col, noise.edge_jump, noise.flying_probability, rng);
      detail::put_point(cloud, row, col, z, rays.x[static_cast<std::size_t>(col)],
                        rays.y[static_cast<std::size_t>(row)], max_range, &noise.depth, &rng);
    }
  }
  const double t = std::min(std::max(level, 0.0), 1.0);
  detail::drop_patches(noise.dropout_bottom + t * (noise.dropout_top - noise.dropout_bottom), noise,
                       rng, cloud);
  return cloud;
}

}  // namespace sim
}  // namespace agrimot
