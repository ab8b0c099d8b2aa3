#include "agrimot/filter/constant_position.hpp"

#include <limits>

#include <Eigen/Core>
#include <catch2/catch.hpp>

#include "agrimot/core/error.hpp"
#include "agrimot/core/gaussian.hpp"

TEST_CASE("ConstantPosition: F = I, Q = q I, H = I, dimensions") {
  const agrimot::ConstantPosition3d model;
  STATIC_REQUIRE(agrimot::ConstantPosition3d::state_dim == 3);
  STATIC_REQUIRE(agrimot::ConstantPosition3d::measurement_dim == 3);
  CHECK(model.q == 1e-3);
  CHECK(model.F(0.7) == Eigen::Matrix3d::Identity());
  CHECK(model.Q(0.7) == Eigen::Matrix3d(Eigen::Vector3d::Constant(1e-3).asDiagonal()));
  CHECK(model.Q(0.0) == model.Q(100.0));
  CHECK(model.H() == Eigen::Matrix3d::Identity());
}

TEST_CASE("ConstantPosition: the initial state is the measurement") {
  Eigen::Matrix3d r;
  r << 2, 0.5, 0,   //
      0.5, 1, 0.1,  //
      0, 0.1, 3;
  const agrimot::Gaussian3d z{Eigen::Vector3d(0.4, -1, 2), r};
  const agrimot::Gaussian3d x = agrimot::ConstantPosition3d{}.initial_state(z);
  CHECK(x.mean == z.mean);
  CHECK(x.cov == z.cov);
}

TEST_CASE("ConstantPosition: negative or non-finite dt and q are rejected") {
  agrimot::ConstantPosition3d model;
  CHECK_THROWS_AS(model.F(-1e-9), agrimot::InvalidArgument);
  CHECK_THROWS_AS(model.Q(-1.0), agrimot::InvalidArgument);
  CHECK_THROWS_AS(model.F(std::numeric_limits<double>::quiet_NaN()), agrimot::InvalidArgument);
  CHECK_THROWS_AS(model.F(std::numeric_limits<double>::infinity()), agrimot::InvalidArgument);
  model.q = -1e-3;
  CHECK_THROWS_AS(model.Q(0.1), agrimot::InvalidArgument);
  model.q = 0;
  CHECK(model.Q(0.1) == Eigen::Matrix3d::Zero());
}

TEST_CASE("ConstantPosition: float scalars and other dimensions") {
  const agrimot::ConstantPosition3f model3f;
  CHECK(model3f.Q(0.1f)(2, 2) == 1e-3f);
  const agrimot::ConstantPosition<double, 2> model2;
  CHECK(model2.F(1.0) == Eigen::Matrix2d::Identity());
}
