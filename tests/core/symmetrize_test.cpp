#include "agrimot/core/symmetrize.hpp"

#include <Eigen/Core>
#include <catch2/catch.hpp>

#include "agrimot/core/error.hpp"

TEST_CASE("symmetrize: averages the two triangles, keeps the diagonal") {
  Eigen::Matrix3d a;
  a << 1, 2, 3,  //
      4, 5, 6,   //
      7, 8, 9;
  agrimot::symmetrize(a);
  Eigen::Matrix3d expected;
  expected << 1, 3, 5,  //
      3, 5, 7,          //
      5, 7, 9;
  CHECK(a == expected);
}

TEST_CASE("symmetrize: the result is exactly symmetric") {
  Eigen::Matrix4d a = Eigen::Matrix4d::Random();
  agrimot::symmetrize(a);
  CHECK(a == a.transpose());
}

TEST_CASE("symmetrize: a non-square dynamic matrix throws") {
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(2, 3);
  CHECK_THROWS_AS(agrimot::symmetrize(a), agrimot::InvalidArgument);
}
