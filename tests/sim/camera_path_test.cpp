#include <catch2/catch.hpp>

#include <cmath>

#include "agrimot/core/error.hpp"
#include "agrimot/sim/camera_path.hpp"

using namespace agrimot::sim;

TEST_CASE("the path has 10 levels of 10 viewpoints on a 0.3 m semicircle looking at the stem") {
  const std::vector<agrimot::SequenceFrame> frames = camera_path(CameraPathConfig{});
  REQUIRE(frames.size() == 100);
  const double pi = 3.14159265358979323846;
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const agrimot::SequenceFrame& f = frames[k];
    const int level = static_cast<int>(k / 10);  // 0-based
    const int i = static_cast<int>(k % 10);
    CHECK(f.index == static_cast<std::int64_t>(k) + 1);
    CHECK(f.stamp == static_cast<double>(k));
    CHECK(f.height_step == level + 1);
    const Eigen::Matrix3d R = f.T_rob_cam.linear();
    CHECK((R.transpose() * R - Eigen::Matrix3d::Identity()).norm() < 1e-12);
    CHECK(R.determinant() == Approx(1.0).margin(1e-12));
    const Eigen::Vector3d p = f.T_rob_cam.translation();
    // Heights 0.5, 0.6, …, 1.4 m; 0.3 m from the stem axis (0, −0.6), on the robot side.
    CHECK(p.z() == Approx(0.5 + 0.1 * level).margin(1e-12));
    CHECK(std::hypot(p.x(), p.y() + 0.6) == Approx(0.3).margin(1e-12));
    CHECK(p.y() >= -0.6 - 1e-12);
    // Viewpoint i of odd levels (1, 3, …) at angle 180° · i / 9 from +x, even levels reversed.
    const int step = level % 2 == 0 ? i : 9 - i;
    const double angle = pi * step / 9;
    CHECK(p.x() == Approx(0.3 * std::cos(angle)).margin(1e-12));
    CHECK(p.y() == Approx(-0.6 + 0.3 * std::sin(angle)).margin(1e-12));
    // The optical axis points at the stem axis at the camera's own height.
    const Eigen::Vector3d to_stem = (Eigen::Vector3d(0, -0.6, p.z()) - p).normalized();
    CHECK(R.col(2).dot(to_stem) == Approx(1.0).margin(1e-12));
    // No roll: image down (camera y) is robot −z, image x is horizontal.
    CHECK(R.col(1).z() == Approx(-1.0).margin(1e-12));
    CHECK(R.col(0).z() == Approx(0.0).margin(1e-12));
  }
  // Neighbouring viewpoints of a level are a chord of 20° apart: 2 · 0.3 · sin(10°) = 0.10419 m;
  // a level ends where the next begins, 0.1 m higher.
  CHECK((frames[1].T_rob_cam.translation() - frames[0].T_rob_cam.translation()).norm() ==
        Approx(0.6 * std::sin(pi / 18)).margin(1e-12));
  CHECK((frames[10].T_rob_cam.translation() - frames[9].T_rob_cam.translation()).norm() ==
        Approx(0.1).margin(1e-12));
}

TEST_CASE("look_at gives x right, y down and rejects a vertical view") {
  // Looking along robot +y with y down (−z): x = y × z = (−z) × (+y) = +x.
  const Eigen::Isometry3d T = look_at({0, 0, 1}, {0, 2, 1});
  CHECK((T.linear().col(0) - Eigen::Vector3d::UnitX()).norm() < 1e-15);
  CHECK((T.linear().col(1) + Eigen::Vector3d::UnitZ()).norm() < 1e-15);
  CHECK((T.linear().col(2) - Eigen::Vector3d::UnitY()).norm() < 1e-15);
  CHECK_THROWS_AS(look_at({0, 0, 1}, {0, 0, 0}), agrimot::InvalidArgument);
}

TEST_CASE("a path with too few levels or viewpoints is rejected") {
  CameraPathConfig c;
  c.viewpoints = 1;
  CHECK_THROWS_AS(camera_path(c), agrimot::InvalidArgument);
  c = CameraPathConfig{};
  c.heights = 0;
  CHECK_THROWS_AS(camera_path(c), agrimot::InvalidArgument);
  c = CameraPathConfig{};
  c.radius = -0.3;
  CHECK_THROWS_AS(camera_path(c), agrimot::InvalidArgument);
}
