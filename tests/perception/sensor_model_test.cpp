#include "agrimot/perception/sensor_model.hpp"

#include <cmath>
#include <limits>

#include <catch2/catch.hpp>

using agrimot::DepthNoiseModel;
using Eigen::Matrix3d;
using Eigen::Vector3d;

TEST_CASE("ray_covariance: along the optical axis", "[perception][sensor_model]") {
  const Matrix3d S = agrimot::ray_covariance(Vector3d(0, 0, 2.5), 0.004, 0.001);
  Matrix3d expected = Matrix3d::Zero();
  expected.diagonal() << 1e-6, 1e-6, 16e-6;
  CHECK((S - expected).cwiseAbs().maxCoeff() < 1e-18);
}

TEST_CASE("ray_covariance: float directions and expressions", "[perception][sensor_model]") {
  // Along the y axis: σ∥² on (1, 1), σ⊥² on the other two diagonal entries, in float.
  const Eigen::Matrix3f S = agrimot::ray_covariance(Eigen::Vector3f(0, 3, 0), 0.5f, 0.25f);
  Eigen::Matrix3f expected = Eigen::Matrix3f::Zero();
  expected.diagonal() << 0.0625f, 0.25f, 0.0625f;
  CHECK((S - expected).cwiseAbs().maxCoeff() < 1e-7f);
  // An expression as the direction, and the sensor model at a point given as one.
  const Matrix3d along_z = agrimot::ray_covariance(2 * Vector3d::UnitZ(), 0.004, 0.001);
  CHECK(along_z(2, 2) == Approx(16e-6).epsilon(1e-12));
  CHECK(along_z(0, 0) == Approx(1e-6).epsilon(1e-12));
  const DepthNoiseModel m = DepthNoiseModel::l515();
  CHECK(m.covariance(0.5 * Vector3d::UnitZ()) == m.covariance(Vector3d(0, 0, 0.5)));
}

TEST_CASE("ray_covariance: a ray at 45 degrees in the x-z plane", "[perception][sensor_model]") {
  // u = (1, 0, 1)/√2: u uᵀ = ½ [[1,0,1],[0,0,0],[1,0,1]], I − u uᵀ = [[½,0,−½],[0,1,0],[−½,0,½]].
  const double a = 0.003;
  const double b = 0.002;
  const Matrix3d S = agrimot::ray_covariance(Vector3d(0.7, 0, 0.7), a, b);
  Matrix3d expected;
  expected << (a * a + b * b) / 2, 0, (a * a - b * b) / 2,  //
      0, b * b, 0,                                          //
      (a * a - b * b) / 2, 0, (a * a + b * b) / 2;
  CHECK((S - expected).cwiseAbs().maxCoeff() < 1e-18);
}

TEST_CASE("DepthNoiseModel: L515 values at 0.5 m on the axis", "[perception][sensor_model]") {
  const DepthNoiseModel m = DepthNoiseModel::l515();
  // σ_range = 3.875 mm + 1.125 mm/m · 0.5 m = 4.4375 mm; at 1 m and 9 m the datasheet's 5 and 14.
  CHECK(m.range_sigma(0.5) == Approx(0.0044375).epsilon(1e-12));
  CHECK(m.range_sigma(1.0) == Approx(0.005).epsilon(1e-12));
  CHECK(m.range_sigma(9.0) == Approx(0.014).epsilon(1e-12));
  CHECK(m.lateral_sigma(0.5) == Approx(0.001).epsilon(1e-12));
  const Matrix3d S = m.covariance(Vector3d(0, 0, 0.5));
  const double ext = 0.002 * 0.002;
  CHECK(S(0, 0) == Approx(1e-6 + ext).epsilon(1e-12));
  CHECK(S(1, 1) == Approx(1e-6 + ext).epsilon(1e-12));
  CHECK(S(2, 2) == Approx(0.0044375 * 0.0044375 + ext).epsilon(1e-12));
  CHECK(std::abs(S(0, 1)) + std::abs(S(0, 2)) + std::abs(S(1, 2)) < 1e-20);
}

TEST_CASE("DepthNoiseModel: bad parameters and directions throw", "[perception][sensor_model]") {
  DepthNoiseModel m;
  m.range_sigma_slope = -1e-3;
  CHECK_THROWS_AS(m.check(), agrimot::InvalidArgument);
  m = DepthNoiseModel{};
  m.extrinsic_sigma = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_AS(m.check(), agrimot::InvalidArgument);
  CHECK_NOTHROW(DepthNoiseModel{}.check());
  CHECK_THROWS_AS(agrimot::ray_covariance(Vector3d::Zero(), 1, 1), agrimot::InvalidArgument);
  CHECK_THROWS_AS(
      agrimot::ray_covariance(Vector3d(0, std::numeric_limits<double>::quiet_NaN(), 1), 1, 1),
      agrimot::InvalidArgument);
}
