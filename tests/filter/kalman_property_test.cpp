// The Kalman update's contract on badly scaled and nearly singular input. Property: for any
// finite state and measurement whose covariances are symmetric up to rounding, update() either
// returns a state whose covariance is exactly symmetric and positive definite (its Cholesky
// factorization succeeds) with a finite mean, or throws NumericalError and leaves the state
// unchanged, bit for bit. Checked on thousands of seeded random cases: eigenvalues 1e-12 to 1e12,
// condition numbers up to 1e16 (within one covariance) and 1e24 (between P and R), off-diagonal
// entries perturbed by a few ulps on one side only.
#include <cstring>
#include <random>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <catch2/catch.hpp>

#include "agrimot/core/error.hpp"
#include "agrimot/core/gaussian.hpp"
#include "agrimot/filter/constant_position.hpp"
#include "agrimot/filter/constant_velocity.hpp"
#include "agrimot/filter/kalman.hpp"
#include "random_matrices.hpp"

namespace kalman_property {

/// A covariance of eigenvalues log-uniform in a window of up to 16 decades placed within
/// [1e-12, 1e12], its upper triangle then moved by up to 4 ulps (symmetric within rounding).
template <int N>
Eigen::Matrix<double, N, N> bad_covariance(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> low(-12, 12);
  std::uniform_real_distribution<double> width(0, 16);
  std::uniform_int_distribution<int> ulps(-4, 4);
  const double a = low(rng);
  const double b = std::min(12.0, a + width(rng));
  Eigen::Matrix<double, N, N> m = agrimot_test::random_spd<N>(rng, a, b);
  for (int i = 0; i < N; ++i) {
    for (int j = i + 1; j < N; ++j) {
      for (int k = ulps(rng); k != 0; k += k > 0 ? -1 : 1) {
        m(i, j) = std::nextafter(m(i, j), k > 0 ? 1e300 : -1e300);
      }
    }
  }
  return m;
}

/// Whether two states are the same bit for bit.
template <class State>
bool identical(const State& a, const State& b) {
  return std::memcmp(a.mean.data(), b.mean.data(), sizeof(a.mean)) == 0 &&
         std::memcmp(a.cov.data(), b.cov.data(), sizeof(a.cov)) == 0;
}

/// Runs `count` updates of a state of `model` (state covariance from bad_covariance for every
/// block) and checks the property of the file comment; returns how many threw.
template <class Model>
int check_updates(const Model& model, int count, std::mt19937_64& rng) {
  constexpr int n = Model::state_dim;
  using State = agrimot::Gaussian<double, n>;
  int threw = 0;
  for (int k = 0; k < count; ++k) {
    State x{agrimot_test::random_vector<n>(rng, 10), bad_covariance<n>(rng)};
    const agrimot::Gaussian3d z{agrimot_test::random_vector<3>(rng, 10), bad_covariance<3>(rng)};
    const State before = x;
    try {
      agrimot::update(model, x, z);
    } catch (const agrimot::NumericalError&) {
      ++threw;
      INFO("case " << k << ": threw, and must leave the state as it was");
      REQUIRE(identical(x, before));
      continue;
    }
    INFO("case " << k << ": P =\n"
                 << before.cov << "\nR =\n"
                 << z.cov << "\nupdated P =\n"
                 << x.cov);
    REQUIRE(x.mean.allFinite());
    REQUIRE(x.cov == x.cov.transpose());
    REQUIRE(Eigen::LLT<Eigen::Matrix<double, n, n>>(x.cov).info() == Eigen::Success);
    REQUIRE(x.cov.diagonal().minCoeff() > 0);
  }
  return threw;
}

}  // namespace kalman_property

TEST_CASE(
    "kalman_update_not_positive_definite: badly scaled covariances give an SPD result or "
    "NumericalError with the state kept",
    "[filter][numerics]") {
  std::mt19937_64 rng(1e12);
  SECTION("constant position (H = I)") {
    const int threw = kalman_property::check_updates(agrimot::ConstantPosition3d(), 4000, rng);
    WARN(threw << " of 4000 updates threw NumericalError");
  }
  SECTION("constant velocity (general H)") {
    const int threw = kalman_property::check_updates(agrimot::ConstantVelocity3d(), 2000, rng);
    WARN(threw << " of 2000 updates threw NumericalError");
  }
}
