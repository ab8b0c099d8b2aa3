#pragma once
/// \file
/// One synthetic tomato plant: a vertical stem, trusses of clustered tomatoes hanging towards the
/// front and the sides, and compound leaves of flat leaflets that grow denser higher up (the
/// lower part of a greenhouse plant is de-leafed, §3.1 of the paper).

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "agrimot/core/error.hpp"
#include "agrimot/sim/detail/random.hpp"
#include "agrimot/sim/scene.hpp"

namespace agrimot {
namespace sim {

/// Shape of a plant, metres and radians. Uniform ranges are [min, max].
struct PlantConfig {
  double stem_radius = 0.01;
  double stem_top = 1.8;
  /// Trusses: attachment heights from first_truss (uniform range) every truss_spacing up to
  /// last_truss; 4–8 tomatoes each, at azimuths within ±truss_spread of the front.
  double first_truss_min = 0.60;
  double first_truss_max = 0.66;
  double truss_spacing_min = 0.14;
  double truss_spacing_max = 0.18;
  double last_truss = 1.56;
  int fruit_min = 4;
  int fruit_max = 8;
  double truss_spread = 1.3;
  /// Mean tomato radius at the lowest and at the highest truss (riper, bigger fruit lower down);
  /// every radius is clamped to [radius_min, radius_max].
  double radius_bottom = 0.031;
  double radius_top = 0.021;
  double radius_min = 0.015;
  double radius_max = 0.035;
  /// Tomato centres stay within half_width of the stem along the row and behind it, and at least
  /// lowest_fruit above the floor, so that the fruit of the plant of interest lies in the ROI.
  double half_width = 0.18;
  double lowest_fruit = 0.42;
  /// Leaves: nodes from leaf_start (uniform range) every ~leaf_spacing up to the stem top; a node
  /// carries a leaf with probability rising from 1/2 at leaf_start to 1 at leaf_full_height.
  double leaf_start_min = 0.75;
  double leaf_start_max = 0.90;
  double leaf_spacing = 0.08;
  double leaf_full_height = 1.3;
  /// Tomatoes stay within `reach` of the stem axis (horizontally), leaflets within leaf_reach:
  /// inside the 0.3 m camera path (what comes nearer a camera is cleared by the greenhouse).
  double reach = 0.2;
  double leaf_reach = 0.3;

  void check() const {
    const bool ok =
        stem_radius > 0 && first_truss_min <= first_truss_max && truss_spacing_min > 0 &&
        truss_spacing_min <= truss_spacing_max && fruit_min >= 1 && fruit_min <= fruit_max &&
        radius_min > 0 && radius_min <= radius_max && half_width > 0 &&
        leaf_start_min <= leaf_start_max && leaf_spacing > 0 && reach > 0 && leaf_reach > 0;
    if (!ok) throw InvalidArgument("PlantConfig: inconsistent ranges or non-positive sizes");
  }
};

/// Where a plant stands and which way its fruit faces (a horizontal unit vector).
struct PlantPlacement {
  Eigen::Vector2d stem;
  Eigen::Vector2d front;
  int plant = 0;  ///< index in its row, stored in Fruit::plant
};

namespace detail {

inline Eigen::Vector3d horizontal(const Eigen::Vector2d& v) { return {v.x(), v.y(), 0.0}; }

/// Whether a new tomato fits: inside the plant's fruit zone, clear of the stem and of the plant's
/// tomatoes so far (fruits[first], …).
inline bool fruit_fits(const Fruit& f, const std::vector<Fruit>& fruits, std::size_t first,
                       const PlantPlacement& at, const PlantConfig& c) {
  const Eigen::Vector2d d = f.center.head<2>() - at.stem;
  const Eigen::Vector2d side(-at.front.y(), at.front.x());
  if (std::abs(d.dot(side)) > c.half_width || d.dot(at.front) < -c.half_width) return false;
  if (f.center.z() < c.lowest_fruit) return false;
  if (d.norm() < f.radius + c.stem_radius + 0.003 || d.norm() + f.radius > c.reach) return false;
  for (std::size_t i = first; i < fruits.size(); ++i) {
    const double gap = fruits[i].radius + f.radius + 0.002;
    if ((fruits[i].center - f.center).squaredNorm() < gap * gap) return false;
  }
  return true;
}

/// One truss attached at height z: a peduncle sloping outwards and down, tomatoes hanging from
/// it alternately to either side, smaller towards its tip.
inline void grow_truss(double z, double mean_radius, const PlantPlacement& at, const PlantConfig& c,
                       Random& rng, Scene& scene, int& next_id, std::size_t plant_first) {
  const double azimuth = rng.uniform(-c.truss_spread, c.truss_spread);
  const Eigen::Vector2d side(-at.front.y(), at.front.x());
  const Eigen::Vector3d out = horizontal(std::cos(azimuth) * at.front + std::sin(azimuth) * side);
  const Eigen::Vector3d lateral = Eigen::Vector3d::UnitZ().cross(out);
  const double slope = rng.uniform(0.8, 1.2);  // peduncle angle below the horizontal
  const Eigen::Vector3d along = std::cos(slope) * out - std::sin(slope) * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d base = horizontal(at.stem) + Eigen::Vector3d(0, 0, z) + c.stem_radius * out;
  const int n = rng.uniform_int(c.fruit_min, c.fruit_max);
  const double truss_radius = mean_radius * rng.uniform(0.9, 1.1);
  double s = 0;       // position along the peduncle of the next tomato
  double tip = 0.02;  // peduncle length: up to its last tomato
  for (int k = 0; k < n; ++k) {
    const double r =
        std::min(std::max(truss_radius * (1 - 0.04 * k) * rng.uniform(0.9, 1.1), c.radius_min),
                 c.radius_max);
    const double sign = k % 2 == 0 ? 1.0 : -1.0;
    s += k == 0 ? r + 0.005 : 1.05 * r;
    Fruit f{next_id, at.plant, Eigen::Vector3d::Zero(), r};
    bool placed = false;
    for (int attempt = 0; attempt < 8 && !placed; ++attempt) {
      f.center = base + (s + 0.004 * attempt) * along + sign * r * lateral -
                 (r + 0.01) * Eigen::Vector3d::UnitZ();
      placed = fruit_fits(f, scene.fruits, plant_first, at, c);
    }
    if (!placed) continue;
    scene.fruits.push_back(f);
    ++next_id;
    tip = s;
  }
  scene.stems.push_back(Cylinder{base, along, tip, 0.004});
}

/// The leaflets of one compound leaf at node height z and azimuth `azimuth`: pairs along an
/// arching rachis and one at its tip, tilted and rolled at random, smaller higher up.
inline void grow_leaf(double z, double azimuth, const PlantPlacement& at, const PlantConfig& c,
                      Random& rng, Scene& scene) {
  const Eigen::Vector3d out(std::cos(azimuth), std::sin(azimuth), 0);
  const Eigen::Vector3d lateral = Eigen::Vector3d::UnitZ().cross(out);
  const double rise = std::tan(rng.uniform(0.35, 0.8));
  const double droop = rng.uniform(1.5, 3.0);
  const double length = rng.uniform(0.3, 0.45);
  const double size = 1.2 - 0.4 * std::min(std::max((z - 0.7) / 1.0, 0.0), 1.0);
  const Eigen::Vector3d stem = horizontal(at.stem) + Eigen::Vector3d(0, 0, z);
  const auto rachis = [&](double s) {
    return Eigen::Vector3d(stem + s * out + (s * rise - droop * s * s) * Eigen::Vector3d::UnitZ());
  };
  std::vector<std::pair<double, double>> spots;  // (position along the rachis, side)
  // The plant's geometry steps in metres: an integer count would round differently and grow other
  // plants.
  // NOLINTNEXTLINE(clang-analyzer-security.FloatLoopCounter)
  for (double s = 0.06; s < length - 0.03; s += 0.045) {
    spots.emplace_back(s, 1.0);
    spots.emplace_back(s, -1.0);
  }
  spots.emplace_back(length, 0.0);
  for (const auto& [s, sign] : spots) {
    const double a = rng.uniform(0.05, 0.08) * size;
    const double b = a * rng.uniform(0.45, 0.6);
    Eigen::Vector3d axis_a =
        sign == 0 ? out : Eigen::Vector3d(std::cos(0.7) * sign * lateral + std::sin(0.7) * out);
    axis_a.z() = -rng.uniform(0.0, 0.4);
    axis_a.normalize();
    const Eigen::Vector3d center = rachis(s) + sign * 0.8 * a * axis_a;
    if ((center - stem).head<2>().norm() + a > c.leaf_reach) continue;
    Eigen::Vector3d up = Eigen::Vector3d::UnitZ() - axis_a.z() * axis_a;
    up.normalize();
    const double roll = rng.uniform(-1.0, 1.0);
    const Eigen::Vector3d normal = std::cos(roll) * up + std::sin(roll) * axis_a.cross(up);
    scene.leaflets.push_back(Leaflet{center, axis_a, normal.cross(axis_a), a, b});
  }
}

}  // namespace detail

/// Appends one plant to `scene`: stem, trusses (tomato ids next_id, next_id + 1, …; next_id is
/// advanced) and leaves, drawn from `rng`.
inline void grow_plant(const PlantConfig& c, const PlantPlacement& at, detail::Random& rng,
                       Scene& scene, int& next_id) {
  c.check();
  const Eigen::Vector3d stem_base = detail::horizontal(at.stem);
  scene.stems.push_back(Cylinder{stem_base, Eigen::Vector3d::UnitZ(), c.stem_top, c.stem_radius});
  const std::size_t first = scene.fruits.size();
  // The plant's geometry steps in metres: an integer count would round differently and grow other
  // plants.
  // NOLINTNEXTLINE(clang-analyzer-security.FloatLoopCounter)
  for (double z = rng.uniform(c.first_truss_min, c.first_truss_max); z <= c.last_truss;
       z += rng.uniform(c.truss_spacing_min, c.truss_spacing_max)) {
    const double t =
        std::min(std::max((z - c.first_truss_max) / (c.last_truss - c.first_truss_max), 0.0), 1.0);
    detail::grow_truss(z, c.radius_bottom + t * (c.radius_top - c.radius_bottom), at, c, rng, scene,
                       next_id, first);
  }
  const double start = rng.uniform(c.leaf_start_min, c.leaf_start_max);
  double azimuth = rng.uniform(0.0, 6.283185307179586);
  // The plant's geometry steps in metres: an integer count would round differently and grow other
  // plants.
  // NOLINTNEXTLINE(clang-analyzer-security.FloatLoopCounter)
  for (double z = start; z < c.stem_top - 0.05; z += c.leaf_spacing * rng.uniform(0.8, 1.2)) {
    azimuth += 2.399963229728653 + rng.normal(0.0, 0.17);  // golden angle, ~137.5°
    const double full = std::min(std::max((z - start) / (c.leaf_full_height - start), 0.0), 1.0);
    if (rng.bernoulli(0.5 + 0.5 * full)) detail::grow_leaf(z, azimuth, at, c, rng, scene);
  }
}

}  // namespace sim
}  // namespace agrimot
