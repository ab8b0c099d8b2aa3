#include "agrimot/filter/kalman.hpp"

#include <algorithm>
#include <limits>
#include <random>

#include <Eigen/Core>
#include <Eigen/LU>
#include <catch2/catch.hpp>

#include "agrimot/core/error.hpp"
#include "agrimot/core/gaussian.hpp"
#include "agrimot/filter/constant_position.hpp"
#include "agrimot/filter/constant_velocity.hpp"
#include "random_matrices.hpp"

namespace {

template <int N>
using MatrixL = Eigen::Matrix<long double, N, N>;
template <int N>
using VectorL = Eigen::Matrix<long double, N, 1>;

template <class Derived, class OtherDerived>
double relative_difference(const Eigen::MatrixBase<Derived>& actual,
                           const Eigen::MatrixBase<OtherDerived>& expected) {
  return static_cast<double>((actual.template cast<long double>() - expected).norm() /
                             expected.norm());
}

/// ConstantPosition without its identity_measurement declaration.
struct GeneralPosition : agrimot::ConstantPosition3d {
  static constexpr bool identity_measurement = false;
};

agrimot::Gaussian3d some_state() {
  Eigen::Matrix3d p;
  p << 0.04, 0.01, 0,     //
      0.01, 0.03, 0.005,  //
      0, 0.005, 0.02;
  return {Eigen::Vector3d(0.5, -0.25, 1.0), p};
}

}  // namespace

TEST_CASE("update, constant position: the product of the two Gaussians") {
  // With H = I the posterior is N(x1, P1) N(x2, P2) normalized: P = (P1^-1 + P2^-1)^-1,
  // x = P (P1^-1 x1 + P2^-1 x2), computed here in long double with explicit inverses.
  std::mt19937_64 rng(20240611);
  const agrimot::ConstantPosition3d model;
  double worst_cov = 0;
  double worst_mean = 0;
  for (int trial = 0; trial < 200; ++trial) {
    agrimot::Gaussian3d x{agrimot_test::random_vector<3>(rng, 2),
                          agrimot_test::random_spd<3>(rng, -2, 0)};
    const agrimot::Gaussian3d z{agrimot_test::random_vector<3>(rng, 2),
                                agrimot_test::random_spd<3>(rng, -2, 0)};
    const MatrixL<3> i1 = x.cov.cast<long double>().inverse();
    const MatrixL<3> i2 = z.cov.cast<long double>().inverse();
    const MatrixL<3> cov = (i1 + i2).inverse();
    const VectorL<3> mean =
        cov * (i1 * x.mean.cast<long double>() + i2 * z.mean.cast<long double>());

    agrimot::update(model, x, z);
    worst_cov = std::max(worst_cov, relative_difference(x.cov, cov));
    worst_mean = std::max(worst_mean, relative_difference(x.mean, mean));
    CHECK(x.cov == x.cov.transpose());
  }
  INFO("worst relative error: covariance " << worst_cov << ", mean " << worst_mean);
  CHECK(worst_cov <= 1e-12);
  CHECK(worst_mean <= 1e-12);
}

TEST_CASE("update, constant position: the identity form agrees with the general form") {
  // ConstantPosition declares H = I, so update() leaves out the products with H; GeneralPosition
  // hides the declaration and takes the general form on the same numbers.
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 200; ++trial) {
    agrimot::Gaussian3d x{agrimot_test::random_vector<3>(rng, 2),
                          agrimot_test::random_spd<3>(rng, -2, 0)};
    agrimot::Gaussian3d general = x;
    const agrimot::Gaussian3d z{agrimot_test::random_vector<3>(rng, 2),
                                agrimot_test::random_spd<3>(rng, -2, 0)};
    agrimot::update(agrimot::ConstantPosition3d{}, x, z);
    agrimot::update(GeneralPosition{}, general, z);
    CHECK(x.cov == x.cov.transpose());
    // Both round differently; each is within 1e-12 of the exact posterior (the test above).
    CHECK((x.cov - general.cov).norm() <= 1e-12 * general.cov.norm());
    CHECK((x.mean - general.mean).norm() <= 1e-12 * general.mean.norm());
  }
}

TEST_CASE("update, constant velocity: the information-form posterior") {
  // For a linear Gaussian measurement z = H x + r: P+ = (P^-1 + H^T R^-1 H)^-1 and
  // x+ = P+ (P^-1 x + H^T R^-1 z), in long double.
  std::mt19937_64 rng(7);
  const agrimot::ConstantVelocity3d model;
  const Eigen::Matrix<long double, 3, 6> H = model.H().cast<long double>();
  double worst_cov = 0;
  double worst_mean = 0;
  for (int trial = 0; trial < 200; ++trial) {
    agrimot::Gaussian<double, 6> x{agrimot_test::random_vector<6>(rng, 1),
                                   agrimot_test::random_spd<6>(rng, -2, 0)};
    const agrimot::Gaussian3d z{agrimot_test::random_vector<3>(rng, 1),
                                agrimot_test::random_spd<3>(rng, -2, 0)};
    const MatrixL<6> p_inv = x.cov.cast<long double>().inverse();
    const MatrixL<3> r_inv = z.cov.cast<long double>().inverse();
    const MatrixL<6> cov = (p_inv + H.transpose() * r_inv * H).inverse();
    const VectorL<6> mean = cov * (p_inv * x.mean.cast<long double>() +
                                   H.transpose() * r_inv * z.mean.cast<long double>());

    agrimot::update(model, x, z);
    worst_cov = std::max(worst_cov, relative_difference(x.cov, cov));
    worst_mean = std::max(worst_mean, relative_difference(x.mean, mean));
  }
  INFO("worst relative error: covariance " << worst_cov << ", mean " << worst_mean);
  CHECK(worst_cov <= 1e-12);
  CHECK(worst_mean <= 1e-12);
}

TEST_CASE("predict, constant position: the mean stays, q is added to the variances") {
  const agrimot::ConstantPosition3d model;
  agrimot::Gaussian3d x = some_state();
  const agrimot::Gaussian3d before = x;
  agrimot::predict(model, x, 0.1);
  CHECK(x.mean == before.mean);
  CHECK(x.cov == before.cov + 1e-3 * Eigen::Matrix3d::Identity());
}

TEST_CASE("predict_measurement: (H x, H P H^T) without R") {
  const agrimot::ConstantVelocity3d model;
  agrimot::Gaussian<double, 6> x;
  x.mean << 1, 2, 3, 4, 5, 6;
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) x.cov(i, j) = i == j ? 1.0 + i : 0.01 * (i + j);
  }
  const agrimot::Gaussian3d z = agrimot::predict_measurement(model, x);
  CHECK(z.mean == Eigen::Vector3d(1, 2, 3));
  CHECK(z.cov == x.cov.topLeftCorner<3, 3>());

  const agrimot::Gaussian3d same =
      agrimot::predict_measurement(agrimot::ConstantPosition3d{}, some_state());
  CHECK(same.mean == some_state().mean);
  CHECK(same.cov == some_state().cov);
}

TEST_CASE("update: a precise measurement pulls the state onto it") {
  // One axis by hand: P = 1, R = 1e-6: K = 1 / (1 + 1e-6), P+ = 1e-6 / (1 + 1e-6).
  const agrimot::ConstantPosition3d model;
  agrimot::Gaussian3d x{Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity()};
  const agrimot::Gaussian3d z{Eigen::Vector3d(1, 1, 1), 1e-6 * Eigen::Matrix3d::Identity()};
  agrimot::update(model, x, z);
  for (int i = 0; i < 3; ++i) {
    CHECK(x.mean(i) == Approx(1 / (1 + 1e-6)).epsilon(1e-14));
    CHECK(x.cov(i, i) == Approx(1e-6 / (1 + 1e-6)).epsilon(1e-12));
  }
}

TEST_CASE("predict, update: non-finite input is rejected and leaves the state unchanged") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const agrimot::ConstantPosition3d model;
  const agrimot::Gaussian3d z = some_state();

  agrimot::Gaussian3d x = some_state();
  x.mean(1) = nan;
  CHECK_THROWS_AS(agrimot::predict(model, x, 0.1), agrimot::InvalidArgument);
  CHECK_THROWS_AS(agrimot::update(model, x, z), agrimot::InvalidArgument);
  CHECK_THROWS_AS(agrimot::predict_measurement(model, x), agrimot::InvalidArgument);
  x = some_state();
  x.cov(2, 0) = std::numeric_limits<double>::infinity();
  CHECK_THROWS_AS(agrimot::predict(model, x, 0.1), agrimot::InvalidArgument);

  x = some_state();
  agrimot::Gaussian3d bad_z = z;
  bad_z.mean(0) = nan;
  CHECK_THROWS_WITH(agrimot::update(model, x, bad_z), Catch::Contains("measurement mean"));
  bad_z = z;
  bad_z.cov(1, 1) = nan;
  CHECK_THROWS_WITH(agrimot::update(model, x, bad_z), Catch::Contains("measurement covariance"));
  CHECK(x.mean == some_state().mean);
  CHECK(x.cov == some_state().cov);

  CHECK_THROWS_AS(agrimot::predict(model, x, -0.1), agrimot::InvalidArgument);
  CHECK(x.mean == some_state().mean);
  CHECK(x.cov == some_state().cov);
}

TEST_CASE("update: an innovation covariance that is not positive definite throws NumericalError") {
  const agrimot::ConstantPosition3d model;
  agrimot::Gaussian3d x{Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity()};
  // S = P + R = I - 2I = -I.
  const agrimot::Gaussian3d negative{Eigen::Vector3d::Zero(), -2 * Eigen::Matrix3d::Identity()};
  CHECK_THROWS_AS(agrimot::update(model, x, negative), agrimot::NumericalError);
  // S = 0 + 0.
  agrimot::Gaussian3d certain{Eigen::Vector3d::Zero(), Eigen::Matrix3d::Zero()};
  CHECK_THROWS_AS(agrimot::update(model, certain, agrimot::Gaussian3d{}), agrimot::NumericalError);
  CHECK(x.cov == Eigen::Matrix3d::Identity());
}

TEST_CASE("predict, update: float scalars") {
  const agrimot::ConstantPosition3f model;
  agrimot::Gaussian3f x{Eigen::Vector3f::Zero(), Eigen::Matrix3f::Identity()};
  const agrimot::Gaussian3f z{Eigen::Vector3f(2, 2, 2), Eigen::Matrix3f::Identity()};
  agrimot::update(model, x, z);
  agrimot::predict(model, x, 0.1f);
  CHECK(x.mean(0) == Approx(1.0f).epsilon(1e-6));
  CHECK(x.cov(0, 0) == Approx(0.501f).epsilon(1e-6));
}
