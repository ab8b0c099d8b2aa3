#include <catch2/catch.hpp>

#include <cmath>

#include "agrimot/sim/renderer.hpp"
#include "agrimot/sim/visibility.hpp"

using agrimot::PinholeCamera;
using namespace agrimot::sim;

namespace {

const PinholeCamera kCamera = PinholeCamera::l515_colour_960x540();  // fx = fy = 680, c (480, 270)

/// Camera frame = robot frame, no floor: the scene is given in camera coordinates.
RenderedView render_camera_frame(const Scene& scene) {
  return render(scene, kCamera, Eigen::Isometry3d::Identity());
}

Scene no_floor() {
  Scene s;
  s.floor = false;
  return s;
}

// A sphere of radius r at distance D on the optical axis subtends the cone half-angle asin(r / D):
// its image is the circle of radius fx tan(asin(r / D)) = fx r / sqrt(D² − r²) around (cx, cy).
// r = 0.05, D = 1: 680 · 0.05 / sqrt(0.9975) = 34.0426 px.
constexpr double kDiscRadius = 34.042587;

}  // namespace

TEST_CASE("a sphere on the optical axis covers exactly the pixel centres inside its image circle") {
  Scene scene = no_floor();
  scene.fruits.push_back(Fruit{1, 0, {0.0, 0.0, 1.0}, 0.05});
  const RenderedView view = render_camera_frame(scene);
  int expected = 0;
  for (int row = 0; row < 540; ++row) {
    for (int col = 0; col < 960; ++col) {
      const double du = col + 0.5 - 480;
      const double dv = row + 0.5 - 270;
      const bool inside = du * du + dv * dv <= kDiscRadius * kDiscRadius;
      expected += inside ? 1 : 0;
      // Pixels well inside or well outside the circle (the boundary is within 0.01 px).
      if (std::abs(std::sqrt(du * du + dv * dv) - kDiscRadius) > 0.01) {
        REQUIRE((view.label[view.index(row, col)] == 0) == inside);
      }
    }
  }
  CHECK(std::abs(view.silhouette[0] - expected) <= 2);
  // The nearest point, 0.95 m ahead; the pixel next to the axis sees it 1e-5 m deeper at most.
  CHECK(view.depth[view.index(269, 479)] == Approx(0.95).margin(1e-5));
  // Its visible box: rows and columns 270 ± (0.5 … 33.5) → 236 … 303, 68 of each.
  const std::vector<VisibleFruit> visible = visible_fruits(view);
  REQUIRE(visible.size() == 1);
  CHECK(visible[0].box.x == 446);
  CHECK(visible[0].box.y == 236);
  CHECK(visible[0].box.w == 68);
  CHECK(visible[0].box.h == 68);
  CHECK(visible[0].pixels == view.silhouette[0]);
}

TEST_CASE("an off-axis sphere appears where the camera projects its centre") {
  Scene scene = no_floor();
  // (0.2, −0.1, 1.2) projects to u = 480 + 680 / 6 = 593.33, v = 270 − 680 / 12 = 213.33.
  scene.fruits.push_back(Fruit{1, 0, {0.2, -0.1, 1.2}, 0.03});
  const RenderedView view = render_camera_frame(scene);
  CHECK(view.label[view.index(213, 593)] == 0);
  // Apparent radius about fx r / D = 680 · 0.03 / 1.2166 = 16.8 px: 20 px away is empty.
  CHECK(view.label[view.index(213, 593 + 20)] == label_of(Surface::nothing));
  CHECK(view.label[view.index(213 - 20, 593)] == label_of(Surface::nothing));
  CHECK(view.label[view.index(213, 593 + 15)] == 0);
}

TEST_CASE("nearer surfaces hide farther ones") {
  Scene scene = no_floor();
  scene.fruits.push_back(Fruit{1, 0, {0.0, 0.0, 1.0}, 0.05});   // far
  scene.fruits.push_back(Fruit{2, 0, {0.02, 0.0, 0.6}, 0.03});  // near, in front of it
  const RenderedView view = render_camera_frame(scene);
  // The pixel at the near sphere's projected centre (480 + 680 · 0.02 / 0.6 = 502.7, 270).
  CHECK(view.label[view.index(270, 502)] == 1);
  CHECK(view.depth[view.index(270, 502)] == Approx(0.57).margin(1e-3));
  const std::vector<VisibleFruit> visible = visible_fruits(view);
  REQUIRE(visible.size() == 2);
  CHECK(visible[0].pixels < view.silhouette[0]);
  CHECK(visible[1].pixels == view.silhouette[1]);
  // Drawing order does not matter.
  std::swap(scene.fruits[0], scene.fruits[1]);
  const RenderedView swapped = render_camera_frame(scene);
  CHECK(swapped.label[swapped.index(270, 502)] == 0);
  CHECK(swapped.depth[swapped.index(270, 502)] == view.depth[view.index(270, 502)]);
}

TEST_CASE("a sphere half hidden behind a leaf has the box of its visible half") {
  Scene scene = no_floor();
  scene.fruits.push_back(Fruit{1, 0, {0.0, 0.0, 1.0}, 0.05});
  // A leaflet facing the camera at z = 0.5 whose edge is the line x = 0 (its ellipse is 20 m
  // tall, so the edge is straight to 1e-7 m over the sphere): it hides columns u < 480.
  scene.leaflets.push_back(
      Leaflet{{-0.5, 0.0, 0.5}, Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitX(), 10.0, 0.5});
  const RenderedView view = render_camera_frame(scene);
  CHECK(view.label[view.index(269, 479)] == label_of(Surface::leaf));
  CHECK(view.depth[view.index(269, 479)] == Approx(0.5).margin(1e-9));
  const std::vector<VisibleFruit> visible = visible_fruits(view);
  REQUIRE(visible.size() == 1);
  // Columns 480 … 513 (u − 480 = 0.5 … 33.5), rows 236 … 303 (column 480 spans them all).
  CHECK(visible[0].box.x == 480);
  CHECK(visible[0].box.y == 236);
  CHECK(visible[0].box.w == 34);
  CHECK(visible[0].box.h == 68);
  CHECK(std::abs(2 * visible[0].pixels - view.silhouette[0]) <= 2);
  // The visible mask holds exactly the sphere's labelled pixels.
  const agrimot::Mask mask = visible_mask(view, visible[0]);
  CHECK(static_cast<int>(mask.count()) == visible[0].pixels);
  CHECK(mask(270, 480));
  CHECK_FALSE(mask(270, 479));
}

TEST_CASE("a stem across the view and the floor are drawn at their depths") {
  Scene scene;
  // Camera 1 m above the floor looking along robot +x: camera z = robot x, camera y = −robot z.
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  T.translation() = Eigen::Vector3d(0, 0, 1);
  // A vertical stem of radius 1 cm, 0.8 m ahead: the central column sees it at 0.79 m.
  scene.stems.push_back(Cylinder{{0.8, 0.0, 0.0}, Eigen::Vector3d::UnitZ(), 2.0, 0.01});
  const RenderedView view = render(scene, kCamera, T);
  CHECK(view.label[view.index(100, 480)] == label_of(Surface::stem));
  CHECK(view.depth[view.index(100, 480)] == Approx(0.79).margin(1e-4));
  // Row 539 (v − cy = 269.5) looks 269.5 / 680 down: it meets the floor at z = 680 / 269.5 m.
  CHECK(view.label[view.index(539, 100)] == label_of(Surface::floor));
  CHECK(view.depth[view.index(539, 100)] == Approx(680.0 / 269.5).epsilon(1e-6));
  // Rows above the horizon (v < 270) see nothing.
  CHECK(view.label[view.index(10, 100)] == label_of(Surface::nothing));
  CHECK(std::isinf(view.depth[view.index(10, 100)]));
}
