#include <catch2/catch.hpp>

#include "agrimot/core/error.hpp"
#include "agrimot/dataset/pinhole_camera.hpp"

using agrimot::PinholeCamera;

TEST_CASE("a point projects to fx x / z + cx, fy y / z + cy and its ray comes back") {
  const PinholeCamera camera{640, 480, 500.0, 400.0, 320.0, 240.0};
  // (0.1, -0.2, 2): u = 500 * 0.05 + 320 = 345, v = 400 * -0.1 + 240 = 200.
  const Eigen::Vector2d uv = camera.project({0.1, -0.2, 2.0});
  CHECK(uv.x() == 345.0);
  CHECK(uv.y() == 200.0);
  const Eigen::Vector3d ray = camera.ray(345.0, 200.0);
  CHECK(ray.x() == Approx(0.05).margin(1e-15));
  CHECK(ray.y() == Approx(-0.1).margin(1e-15));
  CHECK(ray.z() == 1.0);
}

TEST_CASE("the L515 colour camera at 960 x 540 sees about 70 x 43 degrees") {
  const PinholeCamera camera = PinholeCamera::l515_colour_960x540();
  camera.check();
  const double rad_to_deg = 180.0 / 3.14159265358979323846;
  // Intel's datasheet: RGB field of view 70° ± 3° by 43° ± 2°.
  CHECK(2 * std::atan(camera.cx / camera.fx) * rad_to_deg == Approx(70.0).margin(3.0));
  CHECK(2 * std::atan(camera.cy / camera.fy) * rad_to_deg == Approx(43.0).margin(2.0));
}

TEST_CASE("a camera with a bad size or intrinsics is rejected") {
  const PinholeCamera good{640, 480, 500.0, 500.0, 320.0, 240.0};
  PinholeCamera bad = good;
  bad.width = 0;
  CHECK_THROWS_AS(bad.check(), agrimot::InvalidArgument);
  bad = good;
  bad.fx = -1;
  CHECK_THROWS_AS(bad.check(), agrimot::InvalidArgument);
  bad = good;
  bad.fy = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_AS(bad.check(), agrimot::InvalidArgument);
  bad = good;
  bad.cy = std::numeric_limits<double>::infinity();
  CHECK_THROWS_AS(bad.check(), agrimot::InvalidArgument);
}
