#pragma once
// Random test inputs for the filter tests: rotations and SPD matrices with a chosen spectrum.

#include <cmath>
#include <random>

#include <Eigen/Core>
#include <Eigen/QR>

namespace agrimot_test {

/// A random orthogonal matrix (Q factor of a Gaussian matrix).
template <int N>
Eigen::Matrix<double, N, N> random_orthogonal(std::mt19937_64& rng) {
  std::normal_distribution<double> normal;
  Eigen::Matrix<double, N, N> g;
  for (int i = 0; i < N * N; ++i) g.data()[i] = normal(rng);
  return Eigen::HouseholderQR<Eigen::Matrix<double, N, N>>(g).householderQ();
}

/// A random symmetric positive definite matrix with eigenvalues log-uniform in
/// [10^log10_min, 10^log10_max] and a random orientation.
template <int N>
Eigen::Matrix<double, N, N> random_spd(std::mt19937_64& rng, double log10_min, double log10_max) {
  std::uniform_real_distribution<double> exponent(log10_min, log10_max);
  Eigen::Matrix<double, N, 1> eigenvalues;
  for (int i = 0; i < N; ++i) eigenvalues(i) = std::pow(10.0, exponent(rng));
  const Eigen::Matrix<double, N, N> q = random_orthogonal<N>(rng);
  Eigen::Matrix<double, N, N> m = q * eigenvalues.asDiagonal() * q.transpose();
  return 0.5 * (m + m.transpose());
}

/// A random vector with entries uniform in [-scale, scale].
template <int N>
Eigen::Matrix<double, N, 1> random_vector(std::mt19937_64& rng, double scale) {
  std::uniform_real_distribution<double> uniform(-scale, scale);
  Eigen::Matrix<double, N, 1> v;
  for (int i = 0; i < N; ++i) v(i) = uniform(rng);
  return v;
}

}  // namespace agrimot_test
