// solve_assignment at the edges of its documented range (finite |c| <= 1e300 or +inf): against
// exhaustive enumeration on matrices up to 6 x 7 and 7 x 6, exactly where sums are exact
// (integers, integers times a power of two, multiples of the smallest subnormal) and within a
// stated rounding bound elsewhere (1e±300, mixtures of 1e300 and 1e-300); rejection of NaN, -inf
// and |c| > 1e300; infeasible matrices; sums of many 1e300 costs without overflow.
#include <Eigen/Core>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>
#include <string>

#include "agrimot/assign/solve_assignment.hpp"
#include "reference_assignment.hpp"

namespace assign_numerics {

using agrimot_test::inf;

/// How the entries of a test matrix are drawn.
enum class Entries {
  integers,          ///< integers in [-3, 6] (many ties)
  huge_integers,     ///< those integers times 2^940 (about 9e282): sums exact
  subnormals,        ///< integers in [0, 9] times the smallest subnormal: sums exact
  huge,              ///< uniform in [-1e300, 1e300]
  tiny,              ///< uniform in [-1e-300, 1e-300]
  huge_and_tiny,     ///< each entry 1e300 or 1e-300 times a uniform in [-1, 1]
  extreme_integers,  ///< each entry -1e300, 0 or 1e300 (ties at the largest magnitude)
};

/// Whether the solver's total must equal brute force's exactly: sums of these are exact.
bool exact(Entries e) {
  return e == Entries::integers || e == Entries::huge_integers || e == Entries::subnormals;
}

double draw_entry(std::mt19937_64& rng, Entries e) {
  std::uniform_int_distribution<int> small(-3, 6);
  std::uniform_real_distribution<double> sym(-1.0, 1.0);
  switch (e) {
    case Entries::integers:
      return small(rng);
    case Entries::huge_integers:
      return std::ldexp(small(rng), 940);
    case Entries::subnormals:
      return (small(rng) + 3) * std::numeric_limits<double>::denorm_min();
    case Entries::huge:
      return 1e300 * sym(rng);
    case Entries::tiny:
      return 1e-300 * sym(rng);
    case Entries::huge_and_tiny:
      return (sym(rng) < 0 ? 1e300 : 1e-300) * sym(rng);
    case Entries::extreme_integers:
      return 1e300 * std::uniform_int_distribution<int>(-1, 1)(rng);
  }
  return 0;
}

/// A rows x cols matrix of `e` entries, each forbidden (+inf) with probability `forbidden`.
Eigen::MatrixXd draw(std::mt19937_64& rng, int rows, int cols, Entries e, double forbidden) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Eigen::MatrixXd c(rows, cols);
  for (int i = 0; i < rows; ++i) {
    for (int j = 0; j < cols; ++j) c(i, j) = unit(rng) < forbidden ? inf : draw_entry(rng, e);
  }
  return c;
}

/// The bound on |solver - brute force| where sums round. Each dual is a sum of at most 2n
/// differences of costs, so it carries at most 4n eps max|c| of rounding; an assignment is
/// judged by n reduced costs, so the solver may prefer one that is worse by up to 4n^2 eps
/// max|c|; brute force's own row-order sums add n eps max|c|. Plus n subnormal steps for costs
/// that are themselves near the subnormals.
double tolerance(const Eigen::MatrixXd& c) {
  double largest = 0;
  for (int i = 0; i < c.rows(); ++i) {
    for (int j = 0; j < c.cols(); ++j) {
      if (c(i, j) < inf) largest = std::max(largest, std::abs(c(i, j)));
    }
  }
  const double n = static_cast<double>(std::max(c.rows(), c.cols()));
  return (4 * n * n + n) * std::numeric_limits<double>::epsilon() * largest +
         n * std::numeric_limits<double>::denorm_min();
}

/// Solves `count` random matrices of `e` entries of up to 6 x 7 (either way round) and compares
/// each with exhaustive enumeration: a well-formed answer, the same number of pairs, the same
/// total exactly (exact sums) or within tolerance().
void compare(std::mt19937_64& rng, Entries e, double forbidden, int count) {
  std::uniform_int_distribution<int> extent(0, 7);
  for (int k = 0; k < count; ++k) {
    int rows = extent(rng);
    int cols = extent(rng);
    if (rows == 7 && cols == 7) cols = 6;
    const Eigen::MatrixXd c = draw(rng, rows, cols, e, forbidden);
    const agrimot::Assignment a = agrimot::solve_assignment(c);
    const agrimot_test::Optimum best = agrimot_test::brute_force(c);
    std::ostringstream what;
    what.precision(17);
    what << "cost =\n"
         << c << "\nsolver " << agrimot_test::pairs(a) << " pairs, " << a.total_cost
         << "; brute force " << best.pairs << " pairs, " << best.cost;
    INFO(what.str());
    const std::string problem = agrimot_test::inconsistency(a, c);
    REQUIRE(problem.empty());
    REQUIRE(std::isfinite(a.total_cost));
    REQUIRE(agrimot_test::pairs(a) == best.pairs);
    if (exact(e)) {
      REQUIRE(a.total_cost == best.cost);
    } else {
      REQUIRE(std::abs(a.total_cost - best.cost) <= tolerance(c));
    }
  }
}

}  // namespace assign_numerics

TEST_CASE("solve_assignment numerics: extreme magnitudes equal brute force", "[assign][numerics]") {
  using assign_numerics::Entries;
  std::mt19937_64 rng(300);
  for (const double forbidden : {0.0, 0.3, 0.7}) {
    for (const Entries e :
         {Entries::integers, Entries::huge_integers, Entries::subnormals, Entries::huge,
          Entries::tiny, Entries::huge_and_tiny, Entries::extreme_integers}) {
      INFO("entries " << static_cast<int>(e) << ", forbidden fraction " << forbidden);
      assign_numerics::compare(rng, e, forbidden, 400);
    }
  }
}

TEST_CASE("solve_assignment numerics: NaN, -inf and |c| > 1e300 throw InvalidArgument",
          "[assign][numerics]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const double bad :
       {nan, -agrimot_test::inf, 1.0001e300, -1e301, 1e308, std::numeric_limits<double>::max()}) {
    for (const auto& [rows, cols] : {std::pair{3, 4}, std::pair{4, 3}, std::pair{1, 1}}) {
      Eigen::MatrixXd c = Eigen::MatrixXd::Constant(rows, cols, 1.0);
      c(rows - 1, cols - 1) = bad;
      INFO(rows << " x " << cols << " with " << bad);
      CHECK_THROWS_AS(agrimot::solve_assignment(c), agrimot::InvalidArgument);
      // The same among forbidden entries (the gated path), and listed sparsely.
      Eigen::MatrixXd gated = Eigen::MatrixXd::Constant(rows, cols, agrimot_test::inf);
      gated(rows - 1, cols - 1) = bad;
      CHECK_THROWS_AS(agrimot::solve_assignment(gated), agrimot::InvalidArgument);
      agrimot::SparseCost sparse{rows, cols, {{0, 0, 1.0}, {rows - 1, cols - 1, bad}}};
      if (rows == 1) sparse.entries.erase(sparse.entries.begin());
      CHECK_THROWS_AS(agrimot::solve_assignment(sparse), agrimot::InvalidArgument);
    }
  }
  const float fnan = std::numeric_limits<float>::quiet_NaN();
  Eigen::MatrixXf f = Eigen::MatrixXf::Ones(2, 3);
  f(1, 2) = fnan;
  CHECK_THROWS_AS(agrimot::solve_assignment(f), agrimot::InvalidArgument);
  f(1, 2) = -std::numeric_limits<float>::infinity();
  CHECK_THROWS_AS(agrimot::solve_assignment(f), agrimot::InvalidArgument);
  // The limits themselves are accepted.
  Eigen::MatrixXd edge(2, 2);
  edge << 1e300, -1e300, -1e300, 1e300;
  const agrimot::Assignment a = agrimot::solve_assignment(edge);
  CHECK(a.total_cost == -2e300);
}

TEST_CASE("solve_assignment numerics: all-forbidden matrices give the empty assignment",
          "[assign][numerics]") {
  for (int rows = 0; rows <= 7; ++rows) {
    for (int cols = 0; cols <= 7; ++cols) {
      const Eigen::MatrixXd c = Eigen::MatrixXd::Constant(rows, cols, agrimot_test::inf);
      const agrimot::Assignment a = agrimot::solve_assignment(c);
      INFO(rows << " x " << cols);
      CHECK(agrimot_test::inconsistency(a, c).empty());
      CHECK(agrimot_test::pairs(a) == 0);
      CHECK(a.total_cost == 0);
      const agrimot::Assignment s = agrimot::solve_assignment(agrimot::SparseCost{rows, cols, {}});
      CHECK(agrimot_test::pairs(s) == 0);
      CHECK(s.total_cost == 0);
    }
  }
}

TEST_CASE("solve_assignment numerics: sums of many 1e300 costs stay finite", "[assign][numerics]") {
  // Costs of -1e300, 0 and 1e300: the duals reach a few 1e302 at most, far from overflow, and
  // the total of a few hundred such entries stays finite. (A total of more than about 1.8e8
  // entries of 1e300 would overflow: far beyond any matrix that fits in memory dense.)
  std::mt19937_64 rng(1300);
  for (const auto& [rows, cols] : {std::pair{300, 300}, std::pair{200, 300}, std::pair{300, 200},
                                   std::pair{40, 50}, std::pair{50, 40}}) {
    const Eigen::MatrixXd c =
        assign_numerics::draw(rng, rows, cols, assign_numerics::Entries::extreme_integers, 0);
    const agrimot::Assignment a = agrimot::solve_assignment(c);
    INFO(rows << " x " << cols);
    REQUIRE(agrimot_test::inconsistency(a, c).empty());
    REQUIRE(std::isfinite(a.total_cost));
    if (rows * cols > 2500) continue;
    // Bellman–Ford successive shortest paths, which keeps no duals, agrees within rounding.
    const agrimot_test::Optimum best = agrimot_test::bellman_ford_ssp(c);
    REQUIRE(agrimot_test::pairs(a) == best.pairs);
    REQUIRE(std::abs(a.total_cost - best.cost) <= assign_numerics::tolerance(c));
  }
}
