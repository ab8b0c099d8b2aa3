#include <catch2/catch.hpp>

#include <cmath>

#include "agrimot/sim/detail/random.hpp"

using agrimot::sim::detail::Random;

TEST_CASE("the generator is SplitMix64") {
  // The reference sequence of SplitMix64 from state 0 (Vigna's splitmix64.c).
  Random rng(0);
  CHECK(rng.next() == 0xe220a8397b1dcdafULL);
  CHECK(rng.next() == 0x6e789e6aa1b965f4ULL);
  CHECK(rng.next() == 0x06c45d188009454fULL);
}

TEST_CASE("uniform and normal variates have the right moments") {
  Random rng(42);
  const int n = 200000;
  double su = 0, suu = 0, sn = 0, snn = 0;
  int below = 0;
  for (int i = 0; i < n; ++i) {
    const double u = rng.uniform();
    REQUIRE(u >= 0.0);
    REQUIRE(u < 1.0);
    su += u;
    suu += u * u;
    const double z = rng.normal();
    sn += z;
    snn += z * z;
    below += z < -1.0 ? 1 : 0;
  }
  // Standard errors: uniform mean 0.29 / sqrt(n) = 6.5e-4, normal mean 1 / sqrt(n) = 2.2e-3.
  CHECK(su / n == Approx(0.5).margin(0.003));
  CHECK(suu / n - (su / n) * (su / n) == Approx(1.0 / 12).margin(0.002));
  CHECK(sn / n == Approx(0.0).margin(0.01));
  CHECK(snn / n == Approx(1.0).margin(0.01));
  // Φ(−1) = 0.158655.
  CHECK(static_cast<double>(below) / n == Approx(0.158655).margin(0.004));
}

TEST_CASE("integers cover their range evenly and equal seeds repeat") {
  Random rng(7);
  int counts[5] = {0, 0, 0, 0, 0};
  for (int i = 0; i < 50000; ++i) ++counts[rng.uniform_int(3, 7) - 3];
  for (const int c : counts) CHECK(c == Approx(10000).margin(400));
  Random a(99);
  Random b(99);
  for (int i = 0; i < 10; ++i) CHECK(a.normal() == b.normal());
  CHECK(agrimot::sim::detail::derive_seed({1, 2, 3}) !=
        agrimot::sim::detail::derive_seed({1, 3, 2}));
}
