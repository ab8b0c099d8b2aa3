#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "agrimot/l515/l515.hpp"

using agrimot::InvalidArgument;
using agrimot::l515::deproject;
using agrimot::l515::deproject_depth;
using agrimot::l515::DistortionModel;
using agrimot::l515::Intrinsics;
using agrimot::l515::project;

namespace {

Intrinsics camera(DistortionModel model) {
  Intrinsics in;
  in.width = 640;
  in.height = 480;
  in.fx = 600;
  in.fy = 500;
  in.ppx = 320;
  in.ppy = 240;
  in.model = model;
  in.coeffs = {0.1, -0.05, 0.001, -0.002, 0.01};  // k1 k2 p1 p2 k3
  in.depth_scale = 0.001;
  return in;
}

}  // namespace

TEST_CASE("deprojection without distortion is the pinhole", "[l515]") {
  // x = (420 - 320) / 600 * 2, y = (140 - 240) / 500 * 2.
  const auto p = deproject(camera(DistortionModel::none), 420, 140, 2.0);
  CHECK(p.x() == Approx(1.0 / 3.0).epsilon(1e-15));
  CHECK(p.y() == Approx(-0.4).epsilon(1e-15));
  CHECK(p.z() == 2.0);
  CHECK(deproject(camera(DistortionModel::none), 320, 240, 0).isZero());
}

TEST_CASE("brown_conrady deprojection inverts the forward distortion", "[l515]") {
  // By hand, for the ray (0.2, -0.1): r² = 0.05, radial = 1 + 0.1·0.05 − 0.05·0.05² + 0.01·0.05³
  // = 1.00487625; x_d = 0.2·radial + 2·p1·x·y + p2·(r² + 2x²) = 0.20067525,
  // y_d = −0.1·radial + 2·p2·x·y + p1·(r² + 2y²) = −0.100337625; u = 600 x_d + 320, v = 500 y_d +
  // 240.
  const Intrinsics in = camera(DistortionModel::brown_conrady);
  const auto p = deproject(in, 440.40515, 189.8311875, 1.5);
  CHECK(p.x() == Approx(0.3).margin(1e-12));
  CHECK(p.y() == Approx(-0.15).margin(1e-12));
  CHECK(p.z() == 1.5);
  const auto pixel = project(in, {0.3, -0.15, 1.5});
  CHECK(pixel.x() == Approx(440.40515).margin(1e-9));
  CHECK(pixel.y() == Approx(189.8311875).margin(1e-9));
}

TEST_CASE("inverse_brown_conrady deprojection inverts the SDK's projection", "[l515]") {
  // The SDK projects this model with the tangential terms at the radially scaled point:
  // (x_f, y_f) = (0.2, −0.1)·1.00487625, x_d = x_f + 2·p1·x_f·y_f + p2·(r² + 2x_f²) with r² of
  // the undistorted ray (0.05): u = 440.4039768466623, v = 189.8316763138907.
  const Intrinsics in = camera(DistortionModel::inverse_brown_conrady);
  const auto p = deproject(in, 440.4039768466623, 189.8316763138907, 1.5);
  CHECK(p.x() == Approx(0.3).margin(1e-12));
  CHECK(p.y() == Approx(-0.15).margin(1e-12));
  const auto pixel = project(in, {0.3, -0.15, 1.5});
  CHECK(pixel.x() == Approx(440.4039768466623).margin(1e-9));
  CHECK(pixel.y() == Approx(189.8316763138907).margin(1e-9));
}

TEST_CASE("a depth image becomes an organized cloud, 0 as NaN", "[l515]") {
  Intrinsics in = camera(DistortionModel::none);
  in.width = 3;
  in.height = 2;
  in.ppx = 1;
  in.ppy = 0.5;
  in.fx = 2;
  in.fy = 4;
  // Rows of 3 depths padded to 4 values; 4000 counts of 0.25 mm = 1 m.
  in.depth_scale = 0.00025;
  const std::vector<std::uint16_t> depth = {4000, 0, 8000, 7, 2000, 4000, 0, 7};
  const auto cloud = deproject_depth(in, depth.data(), 3, 2, 4);
  REQUIRE(cloud.width() == 3);
  REQUIRE(cloud.height() == 2);
  CHECK(cloud.point(0, 0).isApprox(Eigen::Vector3f(-0.5f, -0.125f, 1.0f)));  // (0-1)/2, (0-.5)/4
  CHECK_FALSE(cloud.valid(0, 1));
  CHECK(std::isnan(cloud.point(0, 1).x()));
  CHECK(cloud.point(0, 2).isApprox(Eigen::Vector3f(1.0f, -0.25f, 2.0f)));
  CHECK(cloud.point(1, 0).isApprox(Eigen::Vector3f(-0.25f, 0.0625f, 0.5f)));
  CHECK(cloud.point(1, 1).isApprox(Eigen::Vector3f(0.0f, 0.125f, 1.0f)));
  CHECK_FALSE(cloud.valid(1, 2));
}

TEST_CASE("deprojection rejects bad input", "[l515]") {
  const Intrinsics good = camera(DistortionModel::brown_conrady);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_AS(deproject(good, nan, 1, 1), InvalidArgument);
  CHECK_THROWS_AS(deproject(good, 1, 1, -0.5), InvalidArgument);
  CHECK_THROWS_AS(project(good, {0, 0, 0}), InvalidArgument);
  CHECK_THROWS_AS(project(good, {nan, 0, 1}), InvalidArgument);
  Intrinsics bad = good;
  bad.fx = 0;
  CHECK_THROWS_WITH(deproject(bad, 1, 1, 1), Catch::Contains("fx"));
  bad = good;
  bad.coeffs[3] = nan;
  CHECK_THROWS_WITH(deproject(bad, 1, 1, 1), Catch::Contains("coeffs[3]"));
  bad = good;
  bad.model = static_cast<DistortionModel>(1);  // modified Brown-Conrady: no inverse in the SDK
  CHECK_THROWS_AS(deproject(bad, 1, 1, 1), InvalidArgument);
  const std::vector<std::uint16_t> depth(640 * 480, 1000);
  CHECK_THROWS_AS(deproject_depth(good, depth.data(), 480, 640), InvalidArgument);
  CHECK_THROWS_AS(deproject_depth(good, nullptr, 640, 480), InvalidArgument);
  CHECK_THROWS_AS(deproject_depth(good, depth.data(), 640, 480, 320), InvalidArgument);
}

namespace {

/// rs2_intrinsics' layout, without librealsense.
enum MockDistortion { kMockNone, kMockModified, kMockInverse, kMockFtheta, kMockBrown };
struct MockRs2Intrinsics {
  int width;
  int height;
  float ppx;
  float ppy;
  float fx;
  float fy;
  MockDistortion model;
  float coeffs[5];
};

}  // namespace

TEST_CASE("Intrinsics come from any rs2_intrinsics-shaped struct", "[l515]") {
  const MockRs2Intrinsics rs{960,    540,    481.5f,     272.25f,
                             680.5f, 681.0f, kMockBrown, {0.125f, -0.25f, 0, 0.0625f, 0}};
  const Intrinsics in = agrimot::l515::from_rs2_intrinsics(rs);
  CHECK(in.width == agrimot::l515::color_aligned_width);
  CHECK(in.height == agrimot::l515::color_aligned_height);
  CHECK(in.ppx == 481.5);
  CHECK(in.fy == 681.0);
  CHECK(in.model == DistortionModel::brown_conrady);
  CHECK(in.coeffs[3] == 0.0625);
  CHECK(in.depth_scale == 0.00025);
  MockRs2Intrinsics modified = rs;
  modified.model = kMockModified;
  CHECK_THROWS_AS(agrimot::l515::from_rs2_intrinsics(modified), InvalidArgument);
}
