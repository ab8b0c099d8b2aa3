#include "agrimot/filter/constant_velocity.hpp"

#include <limits>

#include <Eigen/Core>
#include <catch2/catch.hpp>

#include "agrimot/core/error.hpp"
#include "agrimot/core/gaussian.hpp"
#include "agrimot/filter/kalman.hpp"

namespace {

using Model = agrimot::ConstantVelocity3d;
using Matrix6 = Model::StateMatrix;
using Vector6 = Model::StateVector;

bool close(const Matrix6& a, const Matrix6& b, double tolerance) {
  return (a - b).cwiseAbs().maxCoeff() <= tolerance * b.cwiseAbs().maxCoeff();
}

}  // namespace

TEST_CASE("ConstantVelocity: dimensions and defaults") {
  STATIC_REQUIRE(Model::state_dim == 6);
  STATIC_REQUIRE(Model::measurement_dim == 3);
  const Model model;
  CHECK(model.acceleration_psd == 1e-2);
  CHECK(model.initial_velocity_var == 1e-2);
}

TEST_CASE("ConstantVelocity: F moves a point by v dt and keeps v") {
  Vector6 x;
  x << 1, 2, 3, 0.5, -1, 2;
  const Vector6 moved = Model{}.F(0.25) * x;
  Vector6 expected;
  expected << 1.125, 1.75, 3.5, 0.5, -1, 2;
  CHECK(moved == expected);
  CHECK(Model{}.F(0.0) == Matrix6::Identity());
}

TEST_CASE("ConstantVelocity: F(a) F(b) = F(a + b)") {
  const Model model;
  CHECK(model.F(0.25) * model.F(0.5) == model.F(0.75));
}

TEST_CASE("ConstantVelocity: Q(dt) = psd [dt^3/3 I, dt^2/2 I; dt^2/2 I, dt I]") {
  Model model;
  model.acceleration_psd = 2;
  // dt = 3: psd dt^3/3 = 18, psd dt^2/2 = 9, psd dt = 6.
  Matrix6 expected = Matrix6::Zero();
  for (int i = 0; i < 3; ++i) {
    expected(i, i) = 18;
    expected(i, i + 3) = 9;
    expected(i + 3, i) = 9;
    expected(i + 3, i + 3) = 6;
  }
  CHECK(model.Q(3.0) == expected);
  CHECK(model.Q(0.0) == Matrix6::Zero());
}

TEST_CASE("ConstantVelocity: noise over 2 dt is the noise of one step carried on plus the next") {
  // Q(2dt) = F(dt) Q(dt) F(dt)^T + Q(dt): integrating the white acceleration over [0, 2dt] in two
  // halves. By hand for one axis: F Q F^T = psd [7dt^3/3, 3dt^2/2; 3dt^2/2, dt], plus Q(dt) gives
  // psd [8dt^3/3, 2dt^2; 2dt^2, 2dt] = Q(2dt).
  Model model;
  model.acceleration_psd = 0.3;
  for (double dt : {1e-3, 0.1, 1.0, 7.5}) {
    INFO("dt " << dt);
    const Matrix6 F = model.F(dt);
    CHECK(close(F * model.Q(dt) * F.transpose() + model.Q(dt), model.Q(2 * dt), 1e-14));
  }
}

TEST_CASE("ConstantVelocity: predicting dt twice equals predicting 2 dt once") {
  const Model model;
  agrimot::Gaussian<double, 6> once;
  once.mean << 0.1, 0.2, 1.3, 0.05, -0.02, 0.01;
  once.cov = Matrix6::Identity() * 1e-4;
  once.cov(0, 3) = once.cov(3, 0) = 2e-5;
  agrimot::Gaussian<double, 6> twice = once;
  agrimot::predict(model, once, 0.4);
  agrimot::predict(model, twice, 0.2);
  agrimot::predict(model, twice, 0.2);
  CHECK(twice.mean.isApprox(once.mean, 1e-15));
  CHECK(close(twice.cov, once.cov, 1e-14));
  // Position of axis 0 moved by v dt = 0.05 * 0.4.
  CHECK(once.mean(0) == Approx(0.12).epsilon(1e-15));
}

TEST_CASE("ConstantVelocity: H = [I 0] and the initial state") {
  const Model model;
  Eigen::Matrix<double, 3, 6> h = Eigen::Matrix<double, 3, 6>::Zero();
  h.leftCols<3>().setIdentity();
  CHECK(model.H() == h);

  Eigen::Matrix3d r;
  r << 2, 0.5, 0,   //
      0.5, 1, 0.1,  //
      0, 0.1, 3;
  const agrimot::Gaussian3d z{Eigen::Vector3d(0.4, -1, 2), r};
  const agrimot::Gaussian<double, 6> x = model.initial_state(z);
  CHECK(x.mean.head<3>() == z.mean);
  CHECK(x.mean.tail<3>() == Eigen::Vector3d::Zero());
  CHECK(x.cov.topLeftCorner<3, 3>() == r);
  CHECK(x.cov.bottomRightCorner<3, 3>() == Eigen::Matrix3d::Identity() * 1e-2);
  CHECK(x.cov.topRightCorner<3, 3>() == Eigen::Matrix3d::Zero());
  CHECK(x.cov.bottomLeftCorner<3, 3>() == Eigen::Matrix3d::Zero());
}

TEST_CASE("ConstantVelocity: negative or non-finite parameters are rejected") {
  Model model;
  CHECK_THROWS_AS(model.F(-0.1), agrimot::InvalidArgument);
  CHECK_THROWS_AS(model.Q(-0.1), agrimot::InvalidArgument);
  CHECK_THROWS_AS(model.Q(std::numeric_limits<double>::quiet_NaN()), agrimot::InvalidArgument);
  model.acceleration_psd = -1;
  CHECK_THROWS_AS(model.Q(0.1), agrimot::InvalidArgument);
  model.initial_velocity_var = std::numeric_limits<double>::infinity();
  CHECK_THROWS_AS(model.initial_state(agrimot::Gaussian3d{}), agrimot::InvalidArgument);
}

TEST_CASE("ConstantVelocity: float scalars") {
  const agrimot::ConstantVelocity3f model;
  const Eigen::Matrix<float, 6, 6> F = model.F(0.5f);
  CHECK(F(0, 3) == 0.5f);
  CHECK(model.Q(1.0f)(3, 3) == 1e-2f);
}
