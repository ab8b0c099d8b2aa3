#include <Eigen/Core>
#include <catch2/catch.hpp>
#include <random>
#include <sstream>
#include <string>

#include "agrimot/assign/solve_assignment.hpp"
#include "reference_assignment.hpp"

using agrimot::Assignment;
using agrimot::solve_assignment;
using agrimot_test::brute_force;
using agrimot_test::inconsistency;
using agrimot_test::inf;
using agrimot_test::Optimum;

namespace {

/// How a random test matrix is drawn.
struct Recipe {
  bool integer;      ///< small integers in [-3, 6] (many ties), else uniform reals in [0, 1)
  double forbidden;  ///< probability of +inf per entry
  bool blank_lines;  ///< also make a random row and a random column entirely forbidden
};

Eigen::MatrixXd draw(std::mt19937& rng, int rows, int cols, const Recipe& recipe) {
  std::uniform_int_distribution<int> small(-3, 6);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Eigen::MatrixXd c(rows, cols);
  for (int i = 0; i < rows; ++i) {
    for (int j = 0; j < cols; ++j) {
      c(i, j) = recipe.integer ? small(rng) : unit(rng);
      if (unit(rng) < recipe.forbidden) c(i, j) = inf;
    }
  }
  if (recipe.blank_lines && rows > 0 && cols > 0) {
    c.row(std::uniform_int_distribution<int>(0, rows - 1)(rng)).setConstant(inf);
    c.col(std::uniform_int_distribution<int>(0, cols - 1)(rng)).setConstant(inf);
  }
  return c;
}

std::string describe(const Eigen::MatrixXd& c, const Assignment& a, const Optimum& best) {
  std::ostringstream s;
  s << "cost =\n"
    << c << "\nsolver: " << agrimot_test::pairs(a) << " pairs, cost " << a.total_cost
    << "; brute force: " << best.pairs << " pairs, cost " << best.cost;
  return s.str();
}

/// Solves `count` random matrices of up to 7 x 7 and compares each with exhaustive enumeration.
void compare_with_brute_force(std::mt19937& rng, const Recipe& recipe, int count) {
  std::uniform_int_distribution<int> extent(0, 7);
  for (int n = 0; n < count; ++n) {
    const Eigen::MatrixXd c = draw(rng, extent(rng), extent(rng), recipe);
    const Assignment a = solve_assignment(c);
    const Optimum best = brute_force(c);
    const std::string problem = inconsistency(a, c);
    if (!problem.empty()) FAIL(problem << "\n" << describe(c, a, best));
    // Integer costs sum exactly; real ones may differ in the last bits when summed in another
    // order.
    const bool same_cost =
        recipe.integer ? a.total_cost == best.cost : std::abs(a.total_cost - best.cost) <= 1e-12;
    if (agrimot_test::pairs(a) != best.pairs || !same_cost) FAIL(describe(c, a, best));
  }
  SUCCEED("all " << count << " matrices matched");
}

}  // namespace

TEST_CASE("random small matrices equal brute-force enumeration", "[assign][brute]") {
  std::mt19937 rng(20240611);
  SECTION("integer costs with ties") { compare_with_brute_force(rng, {true, 0.0, false}, 3000); }
  SECTION("real costs") { compare_with_brute_force(rng, {false, 0.0, false}, 1500); }
  SECTION("integer costs, some forbidden") {
    compare_with_brute_force(rng, {true, 0.25, false}, 2000);
  }
  SECTION("integer costs, mostly forbidden") {
    compare_with_brute_force(rng, {true, 0.6, false}, 2000);
  }
  SECTION("real costs, some forbidden") {
    compare_with_brute_force(rng, {false, 0.4, false}, 1000);
  }
  SECTION("forbidden rows and columns") { compare_with_brute_force(rng, {true, 0.2, true}, 1500); }
}
