#include <catch2/catch.hpp>

#include <cstdint>
#include <cstring>
#include <vector>

#include "agrimot/sim/camera_path.hpp"
#include "agrimot/sim/detail/random.hpp"
#include "agrimot/sim/greenhouse.hpp"
#include "agrimot/sim/renderer.hpp"
#include "reference_renderer.hpp"

using agrimot::PinholeCamera;
using agrimot::SequenceFrame;
using namespace agrimot::sim;

namespace {

/// The L515 colour camera at a fifth of its resolution (the same field of view): the plain
/// renderer tests every primitive on every pixel, 25 times fewer here.
const PinholeCamera small_camera{192, 108, 136.0, 136.0, 96.0, 54.0};

/// The bits of a float, so that depths compare bit for bit (+0 and −0 apart, NaN equal to itself).
std::uint32_t bits(float f) {
  std::uint32_t b = 0;
  std::memcpy(&b, &f, sizeof b);
  return b;
}

/// The pixels where two views differ in depth (bit for bit) or label.
struct Difference {
  std::size_t depth = 0;
  std::size_t label = 0;
};

Difference compare(const RenderedView& a, const RenderedView& b) {
  REQUIRE(a.width == b.width);
  REQUIRE(a.height == b.height);
  REQUIRE(a.depth.size() == b.depth.size());
  REQUIRE(a.label.size() == b.label.size());
  Difference d;
  for (std::size_t i = 0; i < a.depth.size(); ++i) {
    if (bits(a.depth[i]) != bits(b.depth[i])) ++d.depth;
    if (a.label[i] != b.label[i]) ++d.label;
  }
  return d;
}

/// Renders with both renderers and requires the same depth bits, labels and silhouettes.
void require_same_frames(const Scene& scene, const PinholeCamera& camera,
                         const Eigen::Isometry3d& T_rob_cam) {
  const RenderedView fast = render(scene, camera, T_rob_cam);
  const RenderedView plain = agrimot::test::reference_render(scene, camera, T_rob_cam);
  const Difference d = compare(fast, plain);
  CHECK(d.depth == 0);
  CHECK(d.label == 0);
  CHECK(fast.silhouette == plain.silhouette);
}

/// Whether the box of a tomato reaches across the camera's near plane (the renderer cuts such a
/// box there).
bool across_near_plane(const Fruit& f, const Eigen::Isometry3d& T_rob_cam) {
  const double z = (T_rob_cam.inverse() * f.center).z();
  return z - f.radius <= detail::near_plane && z + f.radius > detail::near_plane;
}

/// A unit vector drawn uniformly from the sphere.
Eigen::Vector3d random_direction(detail::Random& rng) {
  Eigen::Vector3d v(rng.normal(), rng.normal(), rng.normal());
  return v.normalized();
}

/// Primitives scattered in a 1.2 m cube around (0, 0, 0.8) with the camera inside it: some lie
/// behind the camera, some reach across its near plane, leaflets cross its image plane.
Scene random_scene(std::uint64_t seed, int fruits, int leaflets, int stems) {
  detail::Random rng(seed);
  const auto point = [&] {
    return Eigen::Vector3d(rng.uniform(-0.6, 0.6), rng.uniform(-0.6, 0.6), rng.uniform(0.2, 1.4));
  };
  Scene scene;
  for (int i = 0; i < fruits; ++i) {
    scene.fruits.push_back(Fruit{i + 1, 0, point(), rng.uniform(0.015, 0.08)});
  }
  for (int i = 0; i < leaflets; ++i) {
    const Eigen::Vector3d a = random_direction(rng);
    const Eigen::Vector3d b = a.cross(random_direction(rng)).normalized();
    const double half = rng.uniform(0.03, 0.15);
    scene.leaflets.push_back(Leaflet{point(), a, b, half, half * rng.uniform(0.3, 1.0)});
  }
  for (int i = 0; i < stems; ++i) {
    scene.stems.push_back(
        Cylinder{point(), random_direction(rng), rng.uniform(0.05, 0.8), rng.uniform(0.003, 0.03)});
  }
  return scene;
}

/// Camera poses inside the random scenes, looking level, up or down, without roll.
std::vector<Eigen::Isometry3d> poses_in_scene() {
  return {look_at({0.0, 0.0, 0.8}, {0.3, 1.0, 0.8}), look_at({0.1, -0.1, 0.7}, {-1.0, 0.2, 1.1}),
          look_at({-0.05, 0.05, 0.9}, {0.2, -0.4, 0.1})};
}

}  // namespace

TEST_CASE("render draws the default greenhouse as the plain per-pixel renderer does, bit for bit") {
  const std::vector<SequenceFrame> path = camera_path(CameraPathConfig{});
  struct View {
    std::uint64_t seed;
    int plant;
    std::vector<std::size_t> positions;  // on the path: both ends of a level, its middle
  };
  const std::vector<View> views{{1, 0, {0, 9, 47, 99}}, {5, 4, {10, 62}}};
  for (const View& v : views) {
    const Greenhouse g = make_greenhouse(v.seed, v.plant, GreenhouseConfig{});
    for (const std::size_t k : v.positions) {
      CAPTURE(v.seed, v.plant, k);
      require_same_frames(g.scene, small_camera, path[k].T_rob_cam);
    }
  }
}

TEST_CASE("render agrees with the plain renderer on primitives around and behind the camera") {
  int across = 0;
  for (const std::uint64_t seed : {11, 12, 13, 14}) {
    const Scene scene = random_scene(seed, 60, 60, 20);
    for (const Eigen::Isometry3d& pose : poses_in_scene()) {
      CAPTURE(seed);
      require_same_frames(scene, small_camera, pose);
      for (const Fruit& f : scene.fruits) across += across_near_plane(f, pose) ? 1 : 0;
    }
  }
  // The scenes reach the cases the renderer's culling treats apart.
  CHECK(across > 0);
}

TEST_CASE("render agrees with the plain renderer at full resolution, with and without the floor") {
  Scene scene = random_scene(21, 15, 15, 6);
  const PinholeCamera camera = PinholeCamera::l515_colour_960x540();
  for (const bool floor : {true, false}) {
    scene.floor = floor;
    CAPTURE(floor);
    require_same_frames(scene, camera, look_at({0.0, 0.0, 0.8}, {0.3, 1.0, 0.8}));
    require_same_frames(scene, camera, look_at({0.0, -0.2, 0.6}, {0.1, 1.0, 0.3}));
  }
}
