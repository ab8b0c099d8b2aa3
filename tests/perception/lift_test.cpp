#include "agrimot/perception/lift.hpp"

#include <cmath>
#include <limits>
#include <vector>

#include <catch2/catch.hpp>

#include "synthetic_scene.hpp"

using agrimot::Detection2d;
using agrimot::LiftConfig;
using agrimot::LiftResult;
using agrimot::LiftStatus;
using agrimot::Mask;
using agrimot::PositionSource;
using agrimot_test::Pinhole;
using agrimot_test::render;
using agrimot_test::Sphere;
using Eigen::Isometry3d;
using Eigen::Matrix3d;
using Eigen::Vector3d;

namespace {

constexpr double not_a_number = std::numeric_limits<double>::quiet_NaN();

Isometry3d pose(const Matrix3d& R, const Vector3d& t) {
  Isometry3d T = Isometry3d::Identity();
  T.linear() = R;
  T.translation() = t;
  return T;
}

/// Rotation by 90° about z: (x, y, z) → (−y, x, z).
Matrix3d rot_z90() {
  Matrix3d R;
  R << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  return R;
}

/// Rotation by 90° about x: (x, y, z) → (x, −z, y).
Matrix3d rot_x90() {
  Matrix3d R;
  R << 1, 0, 0, 0, 0, -1, 0, 1, 0;
  return R;
}

Detection2d detection(const Mask& mask, double score = 0.9, int label = 1) {
  Detection2d d;
  d.box = agrimot::Boxd{10, 20, 30, 40};
  d.mask = mask;
  d.score = score;
  d.label = label;
  return d;
}

/// Mean of the valid cloud points under the mask, summed here directly.
Vector3d masked_mean(const agrimot::PointCloudd& cloud, const Mask& mask) {
  Vector3d sum = Vector3d::Zero();
  int n = 0;
  for (int row = 0; row < cloud.height(); ++row) {
    for (int col = 0; col < cloud.width(); ++col) {
      if (mask(row, col) && cloud.valid(row, col)) {
        sum += cloud.point(row, col);
        ++n;
      }
    }
  }
  return sum / n;
}

LiftConfig unbounded(LiftConfig c) {
  c.roi = agrimot::Roid{};
  return c;
}

}  // namespace

TEST_CASE("lift: a rendered sphere lands on its centre in the robot frame", "[perception][lift]") {
  const Sphere s{Vector3d(0.02, -0.01, 0.45), 0.03};
  const auto scene = render(Pinhole{}, {s}, 0);
  // Rz(90°): (0.02, −0.01, 0.45) → (0.01, 0.02, 0.45); plus t → (0.06, −0.28, 1.35), inside eq. 1.
  const Isometry3d T = pose(rot_z90(), Vector3d(0.05, -0.3, 0.9));
  for (const LiftConfig& config : {LiftConfig::paper(), LiftConfig::recommended()}) {
    const LiftResult r =
        agrimot::lift(std::vector<Detection2d>{detection(scene.masks[0])}, scene.cloud, T, config);
    REQUIRE(r.detections.size() == 1);
    const agrimot::Detection3d& d = r.detections[0];
    CHECK((d.position.mean - Vector3d(0.06, -0.28, 1.35)).norm() < 1e-9);
    CHECK(d.radius == Approx(0.03).margin(1e-9));
    CHECK(d.source == PositionSource::sphere);
    CHECK(d.label == 1);
    CHECK(d.score == 0.9);
    CHECK(d.box.x == 10);
    CHECK(d.box.h == 40);
    CHECK(r.input_index == std::vector<std::size_t>{0});
    CHECK(r.status == std::vector<LiftStatus>{LiftStatus::sphere});
    CHECK(r.counts.in == 1);
    CHECK(r.counts.rejected == 0);
    CHECK(r.counts.non_valid_sphere == 0);
    CHECK(r.counts.outside_roi == 0);
    CHECK(r.counts.out() == 1);
  }
}

TEST_CASE("lift: paper preset covariance is 0.01 I m^2", "[perception][lift]") {
  const auto scene = render(Pinhole{}, {Sphere{Vector3d(0, 0, 0.5), 0.03}}, 0);
  const LiftResult r =
      agrimot::lift(std::vector<Detection2d>{detection(scene.masks[0])}, scene.cloud,
                    pose(rot_x90(), Vector3d(0, 0, 1)), unbounded(LiftConfig::paper()));
  REQUIRE(r.detections.size() == 1);
  CHECK(r.detections[0].position.cov == 0.01 * Matrix3d::Identity());
}

TEST_CASE("lift: the covariance is rotated into the robot frame", "[perception][lift]") {
  const auto scene = render(Pinhole{}, {Sphere{Vector3d(0.01, 0.02, 0.4), 0.025}}, 0);
  const std::vector<Detection2d> dets{detection(scene.masks[0])};
  LiftConfig config = unbounded(LiftConfig::paper());
  const double a = 1e-4;
  const double b = 4e-4;
  const double c = 9e-4;
  config.fixed_covariance = Eigen::Vector3d(a, b, c).asDiagonal();

  SECTION("90 degrees about z swaps the x and y variances") {
    const auto r = agrimot::lift(dets, scene.cloud, pose(rot_z90(), Vector3d::Zero()), config);
    Matrix3d expected = Matrix3d::Zero();
    expected.diagonal() << b, a, c;
    CHECK((r.detections.at(0).position.cov - expected).cwiseAbs().maxCoeff() < 1e-18);
  }
  SECTION("90 degrees about x swaps y and z") {
    const auto r = agrimot::lift(dets, scene.cloud, pose(rot_x90(), Vector3d::Zero()), config);
    Matrix3d expected = Matrix3d::Zero();
    expected.diagonal() << a, c, b;
    CHECK((r.detections.at(0).position.cov - expected).cwiseAbs().maxCoeff() < 1e-18);
  }
  SECTION("30 degrees about z, by hand") {
    // R = [[co, −si, 0], [si, co, 0], [0, 0, 1]]; R diag(a, b, c) Rᵀ has
    // xx = a co² + b si², yy = a si² + b co², xy = (a − b) si co, zz = c.
    const double co = std::sqrt(3.0) / 2;
    const double si = 0.5;
    Matrix3d R;
    R << co, -si, 0, si, co, 0, 0, 0, 1;
    const auto r = agrimot::lift(dets, scene.cloud, pose(R, Vector3d(0.1, 0.2, 0.3)), config);
    Matrix3d expected;
    expected << a * co * co + b * si * si, (a - b) * si * co, 0,  //
        (a - b) * si * co, a * si * si + b * co * co, 0,          //
        0, 0, c;
    const agrimot::Gaussian3d& g = r.detections.at(0).position;
    CHECK((g.cov - expected).cwiseAbs().maxCoeff() < 1e-18);
    // Mean: R (0.01, 0.02, 0.4) + t.
    const Vector3d mean(co * 0.01 - si * 0.02 + 0.1, si * 0.01 + co * 0.02 + 0.2, 0.4 + 0.3);
    CHECK((g.mean - mean).norm() < 1e-9);
  }
}

TEST_CASE("lift: recommended covariance is the L515 model in the robot frame",
          "[perception][lift]") {
  // Noise-free sphere on the optical axis at 0.5 m: the fit's own covariance vanishes and the
  // camera-frame covariance is diag(σ⊥² + σe², σ⊥² + σe², σr² + σe²) with σr = 3.875 mm +
  // 1.125 mm/m · 0.5 m = 4.4375 mm, σ⊥ = 2 mrad · 0.5 m = 1 mm, σe = 2 mm. Rx(90°) moves the
  // camera's z (depth) variance to the robot's y.
  const auto scene = render(Pinhole{}, {Sphere{Vector3d(0, 0, 0.5), 0.03}}, 0);
  const auto r =
      agrimot::lift(std::vector<Detection2d>{detection(scene.masks[0])}, scene.cloud,
                    pose(rot_x90(), Vector3d(0, 0, 1)), unbounded(LiftConfig::recommended()));
  REQUIRE(r.detections.size() == 1);
  const double lat = 1e-6 + 4e-6;
  const double depth = 0.0044375 * 0.0044375 + 4e-6;
  Matrix3d expected = Matrix3d::Zero();
  expected.diagonal() << lat, depth, lat;
  CHECK((r.detections[0].position.cov - expected).cwiseAbs().maxCoeff() < 1e-12);
}

TEST_CASE("lift: a radius out of range falls back to the centroid (NSF)", "[perception][lift]") {
  for (const Sphere& s : {Sphere{Vector3d(0, 0, 0.6), 0.08}, Sphere{Vector3d(0, 0, 0.3), 0.006}}) {
    CAPTURE(s.radius);
    const auto scene = render(Pinhole{}, {s}, 0);
    const auto r = agrimot::lift(std::vector<Detection2d>{detection(scene.masks[0])}, scene.cloud,
                                 Isometry3d::Identity(), unbounded(LiftConfig::paper()));
    REQUIRE(r.detections.size() == 1);
    CHECK(r.detections[0].source == PositionSource::centroid);
    CHECK(r.detections[0].radius == 0);
    CHECK((r.detections[0].position.mean - masked_mean(scene.cloud, scene.masks[0])).norm() <
          1e-12);
    CHECK(r.counts.non_valid_sphere == 1);
    CHECK(r.status == std::vector<LiftStatus>{LiftStatus::centroid});
  }
}

TEST_CASE("lift: the recommended fallback moves the centroid back to the centre",
          "[perception][lift]") {
  // Sampled uniformly over its silhouette disc (one point per pixel), the visible hemisphere's
  // centroid lies 2r/3 in front of the centre: E[√(r² − ρ²)] over the disc = 2r/3, and the mean
  // squared distance from the axis is r²/2. The sphere fit is made to fail by allowing RANSAC
  // only radii up to 2 cm, so the 3 cm sphere takes the fallback.
  const double radius = 0.03;
  const Sphere s{Vector3d(0.01, 0, 0.45), radius};
  const auto scene = render(Pinhole{}, {s}, 0);
  const std::vector<Detection2d> dets{detection(scene.masks[0])};

  LiftConfig config = unbounded(LiftConfig::recommended());
  config.fit.max_radius = 0.02;
  const auto corrected = agrimot::lift(dets, scene.cloud, Isometry3d::Identity(), config);
  REQUIRE(corrected.detections.size() == 1);
  CHECK(corrected.detections[0].source == PositionSource::centroid);
  // Perspective (the camera sees a cap of half-angle acos(r/|c|) = 86°, sampled slightly
  // non-uniformly) leaves an error of the order r²/|c| = 2 mm.
  CHECK((corrected.detections[0].position.mean - s.center).norm() < 0.002);

  config.centroid_offset_factor = 0;
  const auto plain = agrimot::lift(dets, scene.cloud, Isometry3d::Identity(), config);
  const double offset = (plain.detections.at(0).position.mean - s.center).norm();
  CHECK(offset == Approx(2 * radius / 3).epsilon(0.1));
  // The fallback's covariance carries (r̂/2)² on top of the sensor model: at least 15 mm σ.
  const Matrix3d& cov = corrected.detections[0].position.cov;
  CHECK(cov.eigenvalues().real().minCoeff() > 0.015 * 0.015 * 0.9);
}

TEST_CASE("lift: fewer than four points fall back to the centroid", "[perception][lift]") {
  const auto scene = render(Pinhole{}, {Sphere{Vector3d(0, 0, 0.5), 0.03}}, 0);
  Mask two(120, 160);
  two.set(60, 80, true);
  two.set(60, 81, true);
  const auto r = agrimot::lift(std::vector<Detection2d>{detection(two)}, scene.cloud,
                               Isometry3d::Identity(), unbounded(LiftConfig::paper()));
  REQUIRE(r.detections.size() == 1);
  CHECK(r.detections[0].source == PositionSource::centroid);
  const Vector3d mean = 0.5 * (scene.cloud.point(60, 80) + scene.cloud.point(60, 81));
  CHECK((r.detections[0].position.mean - mean).norm() < 1e-15);
  CHECK(r.counts.non_valid_sphere == 1);
}

TEST_CASE("lift: no valid points under the mask is a rejected detection (RD)",
          "[perception][lift]") {
  const auto scene = render(Pinhole{}, {Sphere{Vector3d(0, 0, 0.5), 0.03}}, 0);
  Mask on_nan(120, 160);  // the corner: background, which has no depth (NaN)
  for (int row = 0; row < 10; ++row) {
    for (int col = 0; col < 10; ++col) on_nan.set(row, col, true);
  }
  const std::vector<Detection2d> dets{detection(Mask(120, 160)), detection(on_nan),
                                      detection(scene.masks[0])};
  const auto r = agrimot::lift(dets, scene.cloud, Isometry3d::Identity(),
                               unbounded(LiftConfig::recommended()));
  CHECK(r.counts.in == 3);
  CHECK(r.counts.rejected == 2);
  CHECK(r.counts.out() == 1);
  CHECK(r.status ==
        std::vector<LiftStatus>{LiftStatus::no_points, LiftStatus::no_points, LiftStatus::sphere});
  CHECK(r.input_index == std::vector<std::size_t>{2});

  // A cloud without any depth: every detection is rejected, nothing throws.
  const agrimot::PointCloudd empty_depth(160, 120);
  const auto none = agrimot::lift(dets, empty_depth, Isometry3d::Identity());
  CHECK(none.counts.rejected == 3);
  CHECK(none.detections.empty());
}

TEST_CASE("lift: NaN points under the mask are skipped", "[perception][lift]") {
  auto scene = render(Pinhole{}, {Sphere{Vector3d(0, 0, 0.5), 0.03}}, 0);
  for (int row = 0; row < 120; row += 2) {
    for (int col = 0; col < 160; ++col) scene.cloud.set(row, col, Vector3d(not_a_number, 0, 0.5));
  }
  const auto r = agrimot::lift(std::vector<Detection2d>{detection(scene.masks[0])}, scene.cloud,
                               Isometry3d::Identity(), unbounded(LiftConfig::recommended()));
  REQUIRE(r.detections.size() == 1);
  CHECK(r.detections[0].source == PositionSource::sphere);
  CHECK((r.detections[0].position.mean - Vector3d(0, 0, 0.5)).norm() < 1e-9);
}

TEST_CASE("lift: detections outside the ROI are dropped and counted", "[perception][lift]") {
  // Camera axes parallel to the robot's, camera at (0.15, 0, 0.5): sphere A at camera x = −0.08
  // is at robot x = 0.07 (inside), sphere B at camera x = 0.1 at robot x = 0.25 (past 0.2).
  const auto scene = render(
      Pinhole{}, {Sphere{Vector3d(-0.08, 0, 0.5), 0.03}, Sphere{Vector3d(0.1, 0, 0.5), 0.03}}, 0);
  const std::vector<Detection2d> dets{detection(scene.masks[0]), detection(scene.masks[1])};
  const Isometry3d T = pose(Matrix3d::Identity(), Vector3d(0.15, 0, 0.5));
  const auto r = agrimot::lift(dets, scene.cloud, T, LiftConfig::recommended());
  CHECK(r.counts.in == 2);
  CHECK(r.counts.outside_roi == 1);
  CHECK(r.status == std::vector<LiftStatus>{LiftStatus::sphere, LiftStatus::outside_roi});
  REQUIRE(r.detections.size() == 1);
  CHECK(r.detections[0].position.mean.x() == Approx(0.07).margin(1e-9));
}

TEST_CASE("lift: box-cropped masks and float clouds give the same result", "[perception][lift]") {
  const Sphere s{Vector3d(0.03, 0.01, 0.42), 0.028};
  const auto scene = render(Pinhole{}, {s}, 1.2);  // with a background wall behind
  const Mask& full = scene.masks[0];
  Mask cropped(120, 160, agrimot::Box<int>{70, 45, 40, 35});
  int copied = 0;
  for (int row = 45; row < 80; ++row) {
    for (int col = 70; col < 110; ++col) {
      cropped.set(row, col, full(row, col));
      copied += full(row, col) ? 1 : 0;
    }
  }
  REQUIRE(static_cast<std::size_t>(copied) == full.count());  // the box holds the whole mask

  agrimot::PointCloudf cloud_f(160, 120);
  for (int row = 0; row < 120; ++row) {
    for (int col = 0; col < 160; ++col) {
      cloud_f.set(row, col, scene.cloud.point(row, col).cast<float>());
    }
  }
  const LiftConfig config = unbounded(LiftConfig::recommended());
  const auto a = agrimot::lift(std::vector<Detection2d>{detection(full)}, scene.cloud,
                               Isometry3d::Identity(), config);
  const auto b = agrimot::lift(std::vector<Detection2d>{detection(cropped)}, scene.cloud,
                               Isometry3d::Identity(), config);
  const auto f = agrimot::lift(
      std::vector<agrimot::ImageDetection<float>>{{agrimot::Boxf{1, 2, 3, 4}, cropped, 0.5f, 2}},
      cloud_f, Isometry3d::Identity(), config);
  REQUIRE(a.detections.size() == 1);
  REQUIRE(b.detections.size() == 1);
  REQUIRE(f.detections.size() == 1);
  CHECK(a.detections[0].position.mean == b.detections[0].position.mean);
  CHECK((a.detections[0].position.mean - s.center).norm() < 1e-9);
  // float32 rounds coordinates by ~3e-8 m at 0.4 m.
  CHECK((f.detections[0].position.mean - s.center).norm() < 1e-6);
  CHECK(f.detections[0].label == 2);
  CHECK(f.detections[0].box.w == 3);
}

TEST_CASE("lift: bad input throws agrimot::InvalidArgument", "[perception][lift]") {
  using agrimot::InvalidArgument;
  const auto scene = render(Pinhole{}, {Sphere{Vector3d(0, 0, 0.5), 0.03}}, 0);
  const std::vector<Detection2d> good{detection(scene.masks[0])};
  const Isometry3d identity = Isometry3d::Identity();

  SECTION("mask frame not the cloud's size") {
    CHECK_THROWS_AS(
        agrimot::lift(std::vector<Detection2d>{detection(Mask(100, 100))}, scene.cloud, identity),
        InvalidArgument);
    CHECK_THROWS_AS(
        agrimot::lift(std::vector<Detection2d>{detection(Mask(160, 120))}, scene.cloud, identity),
        InvalidArgument);  // transposed
    CHECK_THROWS_AS(
        agrimot::lift(std::vector<Detection2d>{detection(Mask())}, scene.cloud, identity),
        InvalidArgument);
  }
  SECTION("pose with NaN, scale or reflection") {
    Isometry3d T = identity;
    T.translation().y() = not_a_number;
    CHECK_THROWS_AS(agrimot::lift(good, scene.cloud, T), InvalidArgument);
    T = identity;
    T.linear()(1, 2) = not_a_number;
    CHECK_THROWS_AS(agrimot::lift(good, scene.cloud, T), InvalidArgument);
    T = identity;
    T.linear() *= 2;
    CHECK_THROWS_AS(agrimot::lift(good, scene.cloud, T), InvalidArgument);
    T = identity;
    T.linear()(2, 2) = -1;
    CHECK_THROWS_AS(agrimot::lift(good, scene.cloud, T), InvalidArgument);
  }
  SECTION("non-finite score or box") {
    std::vector<Detection2d> bad = good;
    bad[0].score = not_a_number;
    CHECK_THROWS_AS(agrimot::lift(bad, scene.cloud, identity), InvalidArgument);
    bad = good;
    bad[0].box.w = std::numeric_limits<double>::infinity();
    CHECK_THROWS_AS(agrimot::lift(bad, scene.cloud, identity), InvalidArgument);
  }
  SECTION("invalid config") {
    LiftConfig c = LiftConfig::paper();
    c.radius_min = 0.06;
    CHECK_THROWS_AS(agrimot::lift(good, scene.cloud, identity, c), InvalidArgument);
    c = LiftConfig::paper();
    c.fixed_covariance(0, 0) = -1;
    CHECK_THROWS_AS(agrimot::lift(good, scene.cloud, identity, c), InvalidArgument);
    c = LiftConfig::paper();
    c.fixed_covariance(0, 1) = 0.005;  // not symmetric
    CHECK_THROWS_AS(agrimot::lift(good, scene.cloud, identity, c), InvalidArgument);
    c = LiftConfig::recommended();
    c.noise.range_sigma_offset = not_a_number;
    CHECK_THROWS_AS(agrimot::lift(good, scene.cloud, identity, c), InvalidArgument);
    c = LiftConfig::recommended();
    c.roi.lower.z() = not_a_number;
    CHECK_THROWS_AS(agrimot::lift(good, scene.cloud, identity, c), InvalidArgument);
  }
  SECTION("no detections is fine") {
    const auto r = agrimot::lift(std::vector<Detection2d>{}, scene.cloud, identity);
    CHECK(r.counts.in == 0);
    CHECK(r.detections.empty());
  }
}

TEST_CASE("LiftCounts: frames add up", "[perception][lift]") {
  agrimot::LiftCounts total;
  total += agrimot::LiftCounts{10, 1, 4, 2};
  total += agrimot::LiftCounts{5, 0, 3, 1};
  CHECK(total.in == 15);
  CHECK(total.rejected == 1);
  CHECK(total.non_valid_sphere == 7);
  CHECK(total.outside_roi == 3);
  CHECK(total.out() == 11);
}

TEST_CASE("lift: a sphere fitted to evenly thinned points", "[perception][lift]") {
  std::vector<Vector3d> pts;
  for (int i = 0; i < 10; ++i) pts.emplace_back(i, 0, 0);
  // Point k of 4 out of 10 is index floor(k · 10 / 4): 0, 2, 5, 7.
  const std::vector<Vector3d> kept = agrimot::detail::evenly_thinned(pts, 4);
  REQUIRE(kept.size() == 4);
  CHECK(kept[0].x() == 0);
  CHECK(kept[1].x() == 2);
  CHECK(kept[2].x() == 5);
  CHECK(kept[3].x() == 7);
  CHECK(agrimot::detail::evenly_thinned(pts, 0).size() == 10);
  CHECK(agrimot::detail::evenly_thinned(pts, 10).size() == 10);

  // 22.5 px radius at 0.2 m on the 150 px focal length: about 1,600 points under the mask.
  const Sphere s{Vector3d(0.01, 0.0, 0.2), 0.03};
  const auto scene = render(Pinhole{}, {s}, 0);
  const std::vector<Detection2d> in{detection(scene.masks[0])};
  LiftConfig all = unbounded(LiftConfig::recommended());
  all.max_fit_points = 0;
  LiftConfig enough = all;
  enough.max_fit_points = 100000;
  LiftConfig thinned = all;
  thinned.max_fit_points = 200;
  const Isometry3d T = Isometry3d::Identity();
  const LiftResult a = agrimot::lift(in, scene.cloud, T, all);
  const LiftResult b = agrimot::lift(in, scene.cloud, T, enough);
  const LiftResult c = agrimot::lift(in, scene.cloud, T, thinned);
  REQUIRE(a.detections.size() == 1);
  REQUIRE(b.detections.size() == 1);
  REQUIRE(c.detections.size() == 1);
  // A limit above the point count changes nothing; exact points thinned still give the sphere.
  CHECK(b.detections[0].position.mean == a.detections[0].position.mean);
  CHECK(b.detections[0].position.cov == a.detections[0].position.cov);
  CHECK((c.detections[0].position.mean - s.center).norm() < 1e-9);
  CHECK(c.detections[0].radius == Approx(0.03).margin(1e-9));
  CHECK(c.detections[0].source == PositionSource::sphere);
  CHECK(LiftConfig::paper().max_fit_points == 0);
}
