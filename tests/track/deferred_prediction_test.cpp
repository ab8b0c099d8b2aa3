// Deferred prediction: k prediction steps applied at once give, to the last bit, what k single
// steps give. The expected values come from the definition: a loop of k additions, and k calls
// of agrimot::predict.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include <agrimot/filter/kalman.hpp>
#include <agrimot/track/detail/deferred_prediction.hpp>
#include "../same_bits.hpp"

using agrimot::detail::repeated_sum;

namespace {

template <class Scalar>
Scalar loop_sum(Scalar s, Scalar q, std::int64_t k) {
  for (std::int64_t i = 0; i < k; ++i) s = s + q;
  return s;
}

using agrimot::test::same_bits;

template <class Scalar>
void check_random_sums(std::uint64_t seed, int cases, std::int64_t max_steps) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> exponent(-14, 3), unit(0, 1);
  for (int t = 0; t < cases; ++t) {
    const auto s = static_cast<Scalar>(std::pow(10.0, exponent(rng)));
    auto q = static_cast<Scalar>(std::pow(10.0, exponent(rng)));
    if (t % 4 == 0) {
      // Exactly halfway between two multiples of the spacing at s: every addition is a tie.
      q = (std::floor(static_cast<Scalar>(8 * unit(rng))) + Scalar(0.5)) *
          agrimot::detail::spacing_at(s).ulp;
    }
    const auto k = static_cast<std::int64_t>(unit(rng) * static_cast<double>(max_steps));
    CAPTURE(s, q, k);
    REQUIRE(same_bits(repeated_sum(s, q, k), loop_sum(s, q, k)));
  }
}

}  // namespace

TEST_CASE("repeated_sum is the loop of additions, to the last bit (double)") {
  check_random_sums<double>(1, 4000, 3000);
  check_random_sums<double>(2, 40, 300000);
}

TEST_CASE("repeated_sum is the loop of additions, to the last bit (float)") {
  check_random_sums<float>(3, 4000, 30000);
}

TEST_CASE("repeated_sum at the edges: no steps, no noise, subnormals, absorption, overflow") {
  CHECK(repeated_sum(0.25, 1e-3, 0) == 0.25);
  CHECK(repeated_sum(0.25, 0.0, 1000000) == 0.25);
  const double tiny = std::numeric_limits<double>::denorm_min();
  CHECK(same_bits(repeated_sum(3 * tiny, 2 * tiny, 100000), loop_sum(3 * tiny, 2 * tiny, 100000)));
  // 1e-17 is below half the spacing at 1: every addition is lost.
  CHECK(repeated_sum(1.0, 1e-17, 1000000000000LL) == 1.0);
  CHECK(same_bits(repeated_sum(1e300, 1e299, 20000), loop_sum(1e300, 1e299, 20000)));
  CHECK(std::isinf(repeated_sum(1e307, 1e306, 200)));  // as the loop, which overflows
  CHECK(std::isinf(loop_sum(1e307, 1e306, 200)));
  // A trillion frames of the paper's q: far beyond any loop, and still one addition per frame.
  const double a_trillion = repeated_sum(1e-3, 1e-3, 1000000000000LL);
  CHECK(a_trillion == Approx(1e9).epsilon(1e-4));
}

TEST_CASE("deferred ConstantPosition prediction equals k calls of predict, to the last bit") {
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> unit(-1, 1);
  for (const double q : {0.0, 1e-7, 1e-3, 0.37}) {
    agrimot::ConstantPosition3d model;
    model.q = q;
    for (int t = 0; t < 50; ++t) {
      Eigen::Matrix3d A;
      for (Eigen::Index i = 0; i < A.size(); ++i) A(i) = unit(rng);
      Eigen::Matrix3d P = 1e-4 * (A * A.transpose() + 0.1 * Eigen::Matrix3d::Identity());
      agrimot::symmetrize(P);
      const agrimot::Gaussian3d start{Eigen::Vector3d(unit(rng), unit(rng), unit(rng)), P};
      const std::int64_t k = 1 + t * 7;
      agrimot::Gaussian3d eager = start;
      for (std::int64_t i = 0; i < k; ++i) agrimot::predict(model, eager, 0.1);
      agrimot::Gaussian3d deferred = start;
      agrimot::detail::DeferredPrediction<agrimot::ConstantPosition3d>::apply(model, deferred, k);
      CAPTURE(q, k);
      CHECK(deferred.mean == eager.mean);
      CHECK(deferred.cov == eager.cov);
    }
  }
}
