#pragma once
/// \file
/// The greenhouse around the plant of interest: its row (plants about 0.4 m apart, the plant of
/// interest at x = 0, y = −0.6 m in front of the robot) and the next row behind it, every plant
/// drawn from the greenhouse seed and its place, so that the same seed always gives the same rows.

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "agrimot/core/error.hpp"
#include "agrimot/sim/camera_path.hpp"
#include "agrimot/sim/detail/random.hpp"
#include "agrimot/sim/plant.hpp"
#include "agrimot/sim/scene.hpp"

namespace agrimot {
namespace sim {

/// Layout of the rows, metres.
struct GreenhouseConfig {
  int plants = 7;                     ///< plants of the row that can be the plant of interest
  double spacing = 0.4;               ///< mean stem distance along the row
  double spacing_jitter = 0.04;       ///< each gap is spacing ± up to this
  int neighbours = 3;                 ///< plants drawn on either side of the plant of interest
  double row_y = -0.6;                ///< stem line of the robot's row (y)
  double next_row_y = -1.4;           ///< stem line of the row behind, whose fruit faces away
  double next_row_half_length = 1.6;  ///< next-row plants drawn within this of x = 0
  /// Primitives nearer than this to a camera position of the full paper path are left out, as the
  /// arm pushes them aside (neighbours' leaves and trusses reach into the path's ends).
  double clearance = 0.08;
  PlantConfig plant;

  void check() const {
    if (plants < 1 || neighbours < 0 || !(spacing > 0) || !(spacing_jitter >= 0) ||
        !(spacing_jitter < spacing) || !(clearance >= 0) || !std::isfinite(row_y) ||
        !std::isfinite(next_row_y) || !std::isfinite(next_row_half_length)) {
      throw InvalidArgument(
          "GreenhouseConfig: need plants >= 1, neighbours >= 0, "
          "0 <= spacing_jitter < spacing, clearance >= 0, finite rows");
    }
    plant.check();
  }
};

/// The rows as one scene; the fruit of the plant of interest comes first, ids 1, 2, ….
struct Greenhouse {
  Scene scene;
  std::size_t interest_fruits = 0;  ///< scene.fruits[0, interest_fruits) are its tomatoes
};

namespace detail {

/// Gap between plants j and j + 1 of the robot's row.
inline double row_gap(std::uint64_t seed, int j, const GreenhouseConfig& c) {
  Random rng(derive_seed({seed, 0x6761, static_cast<std::uint64_t>(j)}));
  return c.spacing + rng.uniform(-c.spacing_jitter, c.spacing_jitter);
}

/// x of plant j relative to plant p along the robot's row.
inline double row_offset(std::uint64_t seed, int p, int j, const GreenhouseConfig& c) {
  double x = 0;
  for (int i = p; i < j; ++i) x += row_gap(seed, i, c);
  for (int i = j; i < p; ++i) x -= row_gap(seed, i, c);
  return x;
}

inline double distance_to_segment(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                  const Eigen::Vector3d& axis, double length) {
  const double s = std::min(std::max((p - a).dot(axis), 0.0), length);
  return (p - a - s * axis).norm();
}

/// Drops the primitives that come within `clearance` of a point of `cameras`.
inline void clear_camera_path(const std::vector<Eigen::Vector3d>& cameras, double clearance,
                              Scene& scene, std::size_t keep_fruits) {
  const auto near = [&](const auto& distance) {
    for (const Eigen::Vector3d& p : cameras) {
      if (distance(p) < clearance) return true;
    }
    return false;
  };
  std::vector<Fruit> fruits(scene.fruits.begin(),
                            scene.fruits.begin() + static_cast<std::ptrdiff_t>(keep_fruits));
  for (std::size_t i = keep_fruits; i < scene.fruits.size(); ++i) {
    const Fruit& f = scene.fruits[i];
    if (!near([&](const Eigen::Vector3d& p) { return (p - f.center).norm() - f.radius; })) {
      fruits.push_back(f);
    }
  }
  scene.fruits = std::move(fruits);
  std::vector<Leaflet> leaflets;
  for (const Leaflet& l : scene.leaflets) {
    if (!near([&](const Eigen::Vector3d& p) { return (p - l.center).norm() - l.a; })) {
      leaflets.push_back(l);
    }
  }
  scene.leaflets = std::move(leaflets);
  std::vector<Cylinder> stems;
  for (const Cylinder& s : scene.stems) {
    if (!near([&](const Eigen::Vector3d& p) {
          return distance_to_segment(p, s.base, s.axis, s.length) - s.radius;
        })) {
      stems.push_back(s);
    }
  }
  scene.stems = std::move(stems);
}

}  // namespace detail

/// The greenhouse of `seed` with plant `plant` (0 … config.plants − 1) of the row as the plant of
/// interest. Throws InvalidArgument on an invalid config or plant.
inline Greenhouse make_greenhouse(std::uint64_t seed, int plant, const GreenhouseConfig& config) {
  config.check();
  if (plant < 0 || plant >= config.plants) {
    throw InvalidArgument("make_greenhouse: plant " + std::to_string(plant) + " is not in 0 … " +
                          std::to_string(config.plants - 1));
  }
  Greenhouse g;
  int next_id = 1;
  const auto grow = [&](std::uint64_t row, int j, const PlantPlacement& at) {
    detail::Random rng(detail::derive_seed({seed, row, static_cast<std::uint64_t>(j)}));
    grow_plant(config.plant, at, rng, g.scene, next_id);
  };
  grow(0, plant, PlantPlacement{{0.0, config.row_y}, {0.0, 1.0}, plant});
  g.interest_fruits = g.scene.fruits.size();
  for (int d = 1; d <= config.neighbours; ++d) {
    for (const int j : {plant - d, plant + d}) {
      const double x = detail::row_offset(seed, plant, j, config);
      grow(0, j, PlantPlacement{{x, config.row_y}, {0.0, 1.0}, j});
    }
  }
  // The next row's plants sit half a spacing off the robot's row, at fixed places along it.
  const double x_plant = detail::row_offset(seed, 0, plant, config);
  const int k_max = static_cast<int>(std::ceil((std::abs(x_plant) + config.next_row_half_length) /
                                               config.spacing)) +
                    1;
  for (int k = -k_max; k <= k_max; ++k) {
    detail::Random jitter(detail::derive_seed({seed, 0x6e72, static_cast<std::uint64_t>(k)}));
    const double x = config.spacing * (k + 0.5) +
                     jitter.uniform(-config.spacing_jitter, config.spacing_jitter) - x_plant;
    if (std::abs(x) > config.next_row_half_length) continue;
    grow(1, k, PlantPlacement{{x, config.next_row_y}, {0.0, -1.0}, k});
  }
  std::vector<Eigen::Vector3d> cameras;
  CameraPathConfig path;
  path.stem = {0.0, config.row_y};
  for (const SequenceFrame& f : camera_path(path)) cameras.push_back(f.T_rob_cam.translation());
  detail::clear_camera_path(cameras, config.clearance, g.scene, g.interest_fruits);
  return g;
}

}  // namespace sim
}  // namespace agrimot
