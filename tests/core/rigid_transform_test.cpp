#include "agrimot/core/rigid_transform.hpp"

#include <cmath>

#include <Eigen/Geometry>
#include <catch2/catch.hpp>

#include "agrimot/core/gaussian.hpp"

namespace {

const double pi = 3.14159265358979323846;

agrimot::Gaussian3d axis_aligned() {
  return {Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(1, 4, 9).asDiagonal()};
}

}  // namespace

TEST_CASE("transform: 90 degrees about z swaps the x and y variances, translation adds") {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.rotate(Eigen::AngleAxisd(pi / 2, Eigen::Vector3d::UnitZ()));
  T.pretranslate(Eigen::Vector3d(10, 20, 30));

  const agrimot::Gaussian3d out = agrimot::transform(T, axis_aligned());
  // (x, y, z) -> (-y, x, z): mean (1, 2, 3) -> (-2, 1, 3), plus the translation.
  CHECK(out.mean.isApprox(Eigen::Vector3d(8, 21, 33), 1e-15));
  const Eigen::Matrix3d expected = Eigen::Vector3d(4, 1, 9).asDiagonal();
  CHECK((out.cov - expected).cwiseAbs().maxCoeff() <= 1e-14);
  CHECK(out.cov == out.cov.transpose());
}

TEST_CASE("transform: 45 degrees about z correlates x and y") {
  // R = [c -c; c c] with c = 1/sqrt(2): R diag(1, 4) R^T = [2.5 -1.5; -1.5 2.5] by hand.
  Eigen::Isometry3d T(Eigen::AngleAxisd(pi / 4, Eigen::Vector3d::UnitZ()));
  const agrimot::Gaussian3d out = agrimot::transform(T, axis_aligned());
  Eigen::Matrix3d expected;
  expected << 2.5, -1.5, 0,  //
      -1.5, 2.5, 0,          //
      0, 0, 9;
  CHECK((out.cov - expected).cwiseAbs().maxCoeff() <= 1e-14);
  const double c = std::sqrt(0.5);
  CHECK(out.mean.isApprox(Eigen::Vector3d(c * (1 - 2), c * (1 + 2), 3), 1e-15));
  CHECK(out.cov == out.cov.transpose());
}

TEST_CASE("transform: an affine transform uses its linear part") {
  Eigen::Affine3d A = Eigen::Affine3d::Identity();
  A.linear() = Eigen::Vector3d(2, 1, 0.5).asDiagonal();  // scales the variances by 4, 1, 0.25
  A.translation() = Eigen::Vector3d(-1, 0, 1);
  const agrimot::Gaussian3d out = agrimot::transform(A, axis_aligned());
  CHECK(out.mean == Eigen::Vector3d(1, 2, 2.5));
  CHECK(out.cov == Eigen::Matrix3d(Eigen::Vector3d(4, 4, 2.25).asDiagonal()));
}

TEST_CASE("transform: float scalars") {
  Eigen::Isometry3f T = Eigen::Isometry3f::Identity();
  T.translation() = Eigen::Vector3f(1, 1, 1);
  const agrimot::Gaussian3f in{Eigen::Vector3f(1, 2, 3), Eigen::Matrix3f::Identity()};
  const agrimot::Gaussian3f out = agrimot::transform(T, in);
  CHECK(out.mean == Eigen::Vector3f(2, 3, 4));
  CHECK(out.cov == Eigen::Matrix3f::Identity());
}
