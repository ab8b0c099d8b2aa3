#include "agrimot/core/chi2.hpp"

#include <cmath>
#include <limits>

#include <catch2/catch.hpp>

#include "agrimot/core/error.hpp"

namespace {

bool close_relative(double actual, double expected, double tolerance) {
  return std::abs(actual - expected) <= tolerance * std::abs(expected);
}

struct Quantile {
  double p;
  int dof;
  double x;
};

}  // namespace

TEST_CASE("chi2_quantile: the paper's gate, 0.95 quantile for 3 DoF") {
  // Paper §2.4.1 rounds it to 7.82; the digits are scipy.stats.chi2.ppf(0.95, 3).
  CHECK(close_relative(agrimot::chi2_quantile(0.95, 3), 7.814727903251179, 1e-12));
}

TEST_CASE("chi2_quantile: tabulated quantiles for dof 1-10 and 30") {
  // Reference: scipy.stats.chi2.ppf(p, dof), SciPy 1.10.1 (Debian python3-scipy); an mpmath 1.2.1
  // root of the regularized incomplete gamma function at 40 digits agrees to 4e-15 on all of them.
  const double ps[] = {0.5, 0.9, 0.95, 0.99, 0.999};
  const struct {
    int dof;
    double x[5];
  } table[] = {
      {1,
       {0.454936423119572, 2.705543454095404, 3.841458820694124, 6.6348966010212145,
        10.827566170662733}},
      {2,
       {1.386294361119891, 4.605170185988092, 5.991464547107979, 9.21034037197618,
        13.815510557964274}},
      {3,
       {2.3659738843753377, 6.251388631170325, 7.814727903251179, 11.344866730144373,
        16.26623619623813}},
      {4,
       {3.3566939800333224, 7.779440339734858, 9.487729036781154, 13.276704135987622,
        18.46682695290317}},
      {5,
       {4.351460191095526, 9.236356899781123, 11.070497693516351, 15.08627246938899,
        20.515005652432873}},
      {6,
       {5.348120627447118, 10.644640675668422, 12.591587243743977, 16.811893829770927,
        22.457744484825323}},
      {7,
       {6.345811195521515, 12.017036623780532, 14.067140449340169, 18.475306906582357,
        24.321886347856854}},
      {8,
       {7.344121497701794, 13.36156613651173, 15.50731305586545, 20.090235029663233,
        26.12448155837614}},
      {9,
       {8.342832692252955, 14.683656573259837, 16.918977604620448, 21.665994333461924,
        27.877164871256568}},
      {10,
       {9.34181776559197, 15.987179172105265, 18.307038053275146, 23.209251158954356,
        29.58829844507442}},
      {30,
       {29.336031516661585, 40.2560237387118, 43.77297182574219, 50.89218131151707,
        59.70306430442994}},
  };
  for (const auto& row : table) {
    for (int i = 0; i < 5; ++i) {
      INFO("dof " << row.dof << ", p " << ps[i]);
      CHECK(close_relative(agrimot::chi2_quantile(ps[i], row.dof), row.x[i], 1e-12));
    }
  }
}

TEST_CASE("chi2_quantile: dof 2 is the exponential distribution, x = -2 ln(1 - p)") {
  const double ps[] = {1e-300, 1e-100, 1e-12, 1e-3, 0.25, 0.5, 0.75, 0.999, 1 - 1e-9, 1 - 1e-15};
  for (double p : ps) {
    INFO("p " << p);
    CHECK(close_relative(agrimot::chi2_quantile(p, 2), -2 * std::log1p(-p), 1e-12));
  }
}

TEST_CASE("chi2_quantile: dof 1 is a squared normal, x = Phi^-1((1 + p) / 2)^2") {
  // z = sqrt(2) erfinv(p) from mpmath 1.2.1 at 40 digits, rounded to 25.
  const struct {
    double p;
    double z;
  } cases[] = {
      {0.5, 0.674489750196081743202227},   {0.9, 1.644853626951472714863849},
      {0.95, 1.959963984540054235524594},  {0.99, 2.575829303548900760978577},
      {0.999, 3.290526731491894793221627},
  };
  for (const auto& c : cases) {
    INFO("p " << c.p);
    CHECK(close_relative(agrimot::chi2_quantile(c.p, 1), c.z * c.z, 1e-12));
  }
}

TEST_CASE("chi2_quantile: far tails and large dof") {
  // Roots of ln P(dof/2, x/2) = ln p (or ln Q = ln(1 - p)) found by mpmath 1.2.1 at 50 digits for
  // the exact double p, rounded to 20 digits.
  const Quantile cases[] = {
      {1e-20, 1, 1.5707963267948964469e-40},
      {0.999999999999, 1, 50.844171332449173431},
      {1e-300, 3, 2.4179879310247045015e-200},
      {1e-20, 3, 1.1223305780454985955e-13},
      {0.999999999999, 3, 58.919800665904697989},
      {1e-300, 30, 1.2846849499559522216e-19},
      {1e-20, 30, 0.60772415969253411599},
      {0.999999999999, 30, 120.05209206752402812},
      {1e-300, 1000, 103.26569817584320385},
      {1e-20, 1000, 640.37429773450072335},
      {0.999999999999, 1000, 1347.6202217646365546},
      {1e-300, 1000000, 948517.81629976136474},
      {1e-20, 1000000, 986957.54287201032276},
      {0.999999999999, 1000000, 1009980.6129055014828},
  };
  for (const auto& c : cases) {
    INFO("dof " << c.dof << ", p " << c.p);
    CHECK(close_relative(agrimot::chi2_quantile(c.p, c.dof), c.x, 1e-12));
  }
}

TEST_CASE("chi2_quantile: a quantile below the smallest double is 0") {
  // The dof-1 quantile of p = 1e-300 is about (pi/2) 1e-600.
  CHECK(agrimot::chi2_quantile(1e-300, 1) == 0.0);
}

TEST_CASE("chi2_quantile: rejects p outside (0, 1) and dof < 1") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (double p : {0.0, 1.0, -0.1, 1.5, nan}) {
    CHECK_THROWS_AS(agrimot::chi2_quantile(p, 3), agrimot::InvalidArgument);
  }
  CHECK_THROWS_AS(agrimot::chi2_quantile(0.95, 0), agrimot::InvalidArgument);
  CHECK_THROWS_AS(agrimot::chi2_quantile(0.95, -3), agrimot::InvalidArgument);
  CHECK_THROWS_WITH(agrimot::chi2_quantile(0.95, 0), Catch::Contains("dof"));
}

TEST_CASE("detail::gamma_tail_logs: regularized incomplete gamma P and Q") {
  // P(a, y) from mpmath 1.2.1 at 50 digits (y^a e^-y / Gamma(a+1) 1F1(1; a+1; y)), Q = 1 - P.
  const struct {
    int n;  // a = n / 2
    double y;
    double lower;
    double upper;
  } cases[] = {
      {1, 0.1, 0.34527915398142297956, 0.65472084601857702044},
      {3, 2.0, 0.7385358700508893778, 0.2614641299491106222},
      {5, 10.0, 0.99875026943696862459, 0.0012497305630313754119},
      {30, 40.0, 0.99999802437675650894, 1.9756232434910639275e-6},
      {30, 10.0, 0.083458472934662824911, 0.91654152706533717509},
      {1000, 520.0, 0.81530885090125639576, 0.18469114909874360424},
  };
  for (const auto& c : cases) {
    INFO("a " << c.n / 2.0 << ", y " << c.y);
    const auto tails = agrimot::detail::gamma_tail_logs(c.n, c.y, std::log(c.y));
    CHECK(close_relative(std::exp(tails.lower), c.lower, 1e-13));
    CHECK(close_relative(std::exp(tails.upper), c.upper, 1e-13));
  }
}
