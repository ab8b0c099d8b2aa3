// 10^6 random predict/update steps keep the covariance exactly symmetric and positive definite,
// with measurement covariances from 1e-12 m² (far more precise than the state) to 1e4 m² (far
// less) and process noise up to 1e6: the regime where the short form P = (I - K H) P loses
// definiteness, which this test catches.

#include <cstddef>
#include <random>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <catch2/catch.hpp>

#include "agrimot/core/gaussian.hpp"
#include "agrimot/filter/constant_position.hpp"
#include "agrimot/filter/constant_velocity.hpp"
#include "agrimot/filter/kalman.hpp"
#include "random_matrices.hpp"

namespace {

constexpr int chains = 5;
constexpr int steps_per_chain = 100000;
constexpr int eigen_check_every = 1000;

/// Measurements with covariances of every scale: eigenvalues 10^[-12, 4] spread by up to 10^3.
std::vector<agrimot::Gaussian3d> measurement_pool(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> scale(-12, 4);
  std::uniform_real_distribution<double> spread(0, 3);
  std::vector<agrimot::Gaussian3d> pool;
  for (int i = 0; i < 256; ++i) {
    const double low = scale(rng);
    pool.push_back({agrimot_test::random_vector<3>(rng, 1),
                    agrimot_test::random_spd<3>(rng, low, low + spread(rng))});
  }
  return pool;
}

/// Smallest eigenvalue of the correlation matrix D^-1/2 P D^-1/2 (D = diag P), or -1 when a
/// variance is not positive. It is positive exactly when P is positive definite (a congruence keeps
/// the signs of the eigenvalues), and unlike P's own eigenvalues it stays computable when the
/// variances differ by more than 1/epsilon, as position and velocity do under large psd.
template <class Matrix>
double min_correlation_eigenvalue(const Matrix& P) {
  if (!(P.diagonal().minCoeff() > 0)) return -1;
  const auto scale = P.diagonal().cwiseSqrt().cwiseInverse().asDiagonal();
  const Matrix correlation = scale * P * scale;
  return Eigen::SelfAdjointEigenSolver<Matrix>(correlation, Eigen::EigenvaluesOnly)
      .eigenvalues()
      .minCoeff();
}

struct ChainResult {
  long asymmetric = 0;        ///< steps after which P != P^T
  long not_cholesky = 0;      ///< steps after which the Cholesky factorization of P failed
  long not_positive = 0;      ///< sampled steps with min_correlation_eigenvalue <= 0
  double min_eigenvalue = 1;  ///< smallest sampled min_correlation_eigenvalue
};

template <class Model>
ChainResult run_chain(const Model& model, double max_dt, std::mt19937_64& rng,
                      const std::vector<agrimot::Gaussian3d>& pool) {
  using State = agrimot::Gaussian<double, Model::state_dim>;
  using Matrix = typename Model::StateMatrix;
  std::uniform_int_distribution<std::size_t> pick(0, pool.size() - 1);
  std::uniform_real_distribution<double> dt(0, max_dt);
  ChainResult result;
  State x = model.initial_state(pool[pick(rng)]);
  for (int step = 0; step < steps_per_chain; ++step) {
    agrimot::predict(model, x, dt(rng));
    agrimot::update(model, x, pool[pick(rng)]);
    if (!(x.cov == x.cov.transpose())) ++result.asymmetric;
    if (Eigen::LLT<Matrix>(x.cov).info() != Eigen::Success) ++result.not_cholesky;
    if (step % eigen_check_every == 0) {
      const double smallest = min_correlation_eigenvalue(x.cov);
      if (!(smallest > 0)) ++result.not_positive;
      if (smallest < result.min_eigenvalue) result.min_eigenvalue = smallest;
    }
  }
  return result;
}

template <class Model>
void check_chain(const Model& model, double max_dt, std::mt19937_64& rng,
                 const std::vector<agrimot::Gaussian3d>& pool) {
  const ChainResult r = run_chain(model, max_dt, rng, pool);
  INFO("smallest sampled correlation eigenvalue: " << r.min_eigenvalue);
  CHECK(r.asymmetric == 0);
  CHECK(r.not_cholesky == 0);
  CHECK(r.not_positive == 0);
}

}  // namespace

TEST_CASE("Kalman filter, constant position: 5 x 10^5 steps stay symmetric positive definite") {
  std::mt19937_64 rng(1);
  const auto pool = measurement_pool(rng);
  const double process_noise[chains] = {1e-3, 0, 1e-12, 1e2, 1e6};
  for (double q : process_noise) {
    INFO("q " << q);
    agrimot::ConstantPosition3d model;
    model.q = q;
    check_chain(model, 1.0, rng, pool);
  }
}

TEST_CASE("Kalman filter, constant velocity: 5 x 10^5 steps stay symmetric positive definite") {
  std::mt19937_64 rng(2);
  const auto pool = measurement_pool(rng);
  const double psd[chains] = {1e-2, 0, 1e-8, 1e2, 1e6};
  for (double s : psd) {
    INFO("acceleration psd " << s);
    agrimot::ConstantVelocity3d model;
    model.acceleration_psd = s;
    check_chain(model, 0.5, rng, pool);
  }
}
