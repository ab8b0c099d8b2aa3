#pragma once
/// \file
/// The primitives of the synthetic greenhouse, in the robot frame (metres): tomatoes as spheres,
/// leaflets as flat ellipses, stems and peduncles as cylinders, the floor as a plane.

#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace agrimot {
namespace sim {

/// A tomato: a sphere, robot frame, metres. `id` is unique in its scene; `plant` is the index of
/// its plant in its row.
struct Fruit {
  int id;
  int plant;
  Eigen::Vector3d center;
  double radius;
};

/// A flat elliptic leaflet: centre, unit half-axis directions axis_a ⟂ axis_b and their lengths.
struct Leaflet {
  Eigen::Vector3d center;
  Eigen::Vector3d axis_a;
  Eigen::Vector3d axis_b;
  double a;
  double b;
};

/// A finite cylinder without caps from `base` along the unit `axis` for `length`.
struct Cylinder {
  Eigen::Vector3d base;
  Eigen::Vector3d axis;
  double length;
  double radius;
};

/// What a pixel sees besides a tomato (tomatoes are labelled by their index, >= 0).
enum class Surface : std::int32_t {
  nothing = -1,  ///< no surface within the render distance
  leaf = -2,
  stem = -3,  ///< stems and peduncles
  floor = -4,
};

/// The value of `s` in a RenderedView's labels.
constexpr std::int32_t label_of(Surface s) noexcept { return static_cast<std::int32_t>(s); }

/// Everything the renderer draws. `floor` adds the plane z = 0.
struct Scene {
  std::vector<Fruit> fruits;
  std::vector<Leaflet> leaflets;
  std::vector<Cylinder> stems;
  bool floor = true;
};

}  // namespace sim
}  // namespace agrimot
