#include "agrimot/core/small_cholesky.hpp"

#include <Eigen/Cholesky>
#include <catch2/catch.hpp>
#include <limits>
#include <random>

using agrimot::SmallCholesky;

TEST_CASE("a 3 x 3 factor worked by hand, and solves with it", "[core]") {
  Eigen::Matrix3d A;
  A << 4, 2, 2, 2, 5, 3, 2, 3, 6;
  // L00 = 2, L10 = L20 = 2 / 2 = 1, L11 = sqrt(5 - 1) = 2, L21 = (3 - 1) / 2 = 1,
  // L22 = sqrt(6 - 1 - 1) = 2.
  Eigen::Matrix3d L;
  L << 2, 0, 0, 1, 2, 0, 1, 1, 2;
  const SmallCholesky<double, 3> chol(A);
  REQUIRE(chol.ok());
  CHECK(chol.factor() == L);
  // b = A (1, -1, 2): L⁻¹ b = (3, 0, 4), whose squared norm bᵀ A⁻¹ b = bᵀ (1, -1, 2) = 25.
  const Eigen::Vector3d b(6, 3, 11);
  CHECK(chol.solve_lower(b) == Eigen::Vector3d(3, 0, 4));
  Eigen::Matrix<double, 3, 2> B;
  B.col(0) = b;
  B.col(1) = 2 * b;
  chol.solve_in_place(B);
  CHECK(B.col(0) == Eigen::Vector3d(1, -1, 2));
  CHECK(B.col(1) == Eigen::Vector3d(2, -2, 4));
}

TEST_CASE("the hand-worked 3 x 3 factor in float", "[core]") {
  // The matrix above: every entry of L and of the solves is a small integer, exact in float.
  Eigen::Matrix3f A;
  A << 4, 2, 2, 2, 5, 3, 2, 3, 6;
  Eigen::Matrix3f L;
  L << 2, 0, 0, 1, 2, 0, 1, 1, 2;
  const SmallCholesky<float, 3> chol(A);
  REQUIRE(chol.ok());
  CHECK(chol.factor() == L);
  CHECK(chol.solve_lower(Eigen::Vector3f(6, 3, 11)) == Eigen::Vector3f(3, 0, 4));
  Eigen::Vector3f b(6, 3, 11);
  chol.solve_in_place(b);
  CHECK(b == Eigen::Vector3f(1, -1, 2));
  Eigen::Matrix2f indefinite;
  indefinite << 1, 2, 2, 1;
  CHECK_FALSE((SmallCholesky<float, 2>(indefinite).ok()));
}

TEST_CASE("indefinite, singular and non-finite matrices are reported", "[core]") {
  Eigen::Matrix2d indefinite;
  indefinite << 1, 2, 2, 1;
  CHECK_FALSE((SmallCholesky<double, 2>(indefinite).ok()));
  CHECK_FALSE((SmallCholesky<double, 2>(Eigen::Matrix2d::Zero()).ok()));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j <= i; ++j) {
      for (const double bad : {nan, inf, -inf}) {
        Eigen::Matrix3d A = Eigen::Matrix3d::Identity();
        A(i, j) = bad;
        CAPTURE(i, j, bad);
        CHECK_FALSE((SmallCholesky<double, 3>(A).ok()));
      }
    }
  }
  // Only the lower triangle is read, as Eigen::LLT reads it.
  Eigen::Matrix3d upper_nan = Eigen::Matrix3d::Identity();
  upper_nan(0, 2) = nan;
  CHECK((SmallCholesky<double, 3>(upper_nan).ok()));
}

TEST_CASE("the factor agrees with Eigen's LLT on random covariances", "[core]") {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 1000; ++trial) {
    Eigen::Matrix3d J;
    for (int k = 0; k < 9; ++k) J(k) = u(rng);
    const double scale = std::pow(10.0, 6 * u(rng));
    const Eigen::Matrix3d A = scale * (J * J.transpose() + 1e-3 * Eigen::Matrix3d::Identity());
    const SmallCholesky<double, 3> ours(A);
    const Eigen::LLT<Eigen::Matrix3d> eigen(A);
    REQUIRE(ours.ok());
    const Eigen::Matrix3d L = eigen.matrixL();
    CHECK((ours.factor() - L).cwiseAbs().maxCoeff() <= 1e-12 * L.cwiseAbs().maxCoeff());
  }
}

TEST_CASE("compute() refactors in place, as a new factorisation would", "[core]") {
  SmallCholesky<double, 3> chol;
  CHECK_FALSE(chol.ok());
  Eigen::Matrix3d A;
  A << 4, 2, 2, 2, 5, 3, 2, 3, 6;
  chol.compute(A);
  REQUIRE(chol.ok());
  Eigen::Matrix3d L;
  L << 2, 0, 0, 1, 2, 0, 1, 1, 2;  // worked by hand in the first test
  CHECK(chol.factor() == L);
  // A failed factorisation reports failure, whatever came before.
  chol.compute(-A);
  CHECK_FALSE(chol.ok());
  // And the next one leaves nothing of the earlier ones: diag(9, 1, 4) = diag(3, 1, 2)².
  chol.compute(Eigen::Vector3d(9, 1, 4).asDiagonal());
  REQUIRE(chol.ok());
  CHECK(chol.factor() == Eigen::Matrix3d(Eigen::Vector3d(3, 1, 2).asDiagonal()));
  CHECK(chol.solve_lower(Eigen::Vector3d(3, 1, 2)) == Eigen::Vector3d(1, 1, 1));
}
