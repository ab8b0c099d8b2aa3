#include <Eigen/Core>
#include <catch2/catch.hpp>
#include <random>
#include <vector>

#include "agrimot/assign/detail/jv_solver.hpp"
#include "agrimot/assign/detail/matching_parts.hpp"
#include "agrimot/assign/detail/subproblem_solver.hpp"
#include "agrimot/assign/solve_assignment.hpp"
#include "reference_assignment.hpp"

using agrimot::Assignment;
using agrimot::solve_assignment;
using agrimot::SparseCost;
using agrimot_test::bellman_ford_ssp;
using agrimot_test::inconsistency;
using agrimot_test::inf;
using agrimot_test::Optimum;
using agrimot_test::pairs;

namespace {

/// Integer costs in [0, range) where an entry is allowed with probability `density`.
Eigen::MatrixXd sparse_matrix(std::mt19937& rng, int rows, int cols, double density, int range) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_int_distribution<int> value(0, range - 1);
  Eigen::MatrixXd c(rows, cols);
  for (int i = 0; i < rows; ++i) {
    for (int j = 0; j < cols; ++j) c(i, j) = unit(rng) < density ? value(rng) : inf;
  }
  return c;
}

SparseCost to_sparse(const Eigen::MatrixXd& c) {
  SparseCost s{static_cast<int>(c.rows()), static_cast<int>(c.cols()), {}};
  for (int j = 0; j < c.cols(); ++j) {
    for (int i = 0; i < c.rows(); ++i) {
      if (c(i, j) < inf) s.entries.push_back({i, j, c(i, j)});
    }
  }
  return s;
}

/// One solve of the whole matrix, bypassing the split into connected components.
Optimum whole_solve(const Eigen::MatrixXd& c) {
  const bool transposed = c.rows() > c.cols();
  const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> m =
      transposed ? Eigen::MatrixXd(c.transpose()) : c;
  const int rows = static_cast<int>(m.rows());
  const int cols = static_cast<int>(m.cols());
  agrimot::detail::SubproblemSolver solver;
  solver.reset(rows, cols);
  solver.solve_oriented(m.data(), {nullptr, rows}, {nullptr, cols}, false, false);
  const Assignment a = solver.finish(false);
  return {pairs(a), a.total_cost};
}

}  // namespace

TEST_CASE("component split equals one whole solve and Bellman-Ford on sparse matrices",
          "[assign][components]") {
  std::mt19937 rng(777);
  const std::vector<double> densities = {0.01, 0.03, 0.06, 0.15};
  for (int n = 0; n < 40; ++n) {
    const int rows = n % 2 == 0 ? 50 : 60;
    const int cols = n % 2 == 0 ? 60 : 50;
    const Eigen::MatrixXd c = sparse_matrix(rng, rows, cols, densities[n % 4], 20);
    const Assignment split = solve_assignment(c);
    REQUIRE(inconsistency(split, c).empty());
    const Optimum whole = whole_solve(c);
    const Optimum reference = bellman_ford_ssp(c);
    INFO("case " << n << " density " << densities[n % 4]);
    CHECK(pairs(split) == reference.pairs);
    CHECK(split.total_cost == reference.cost);
    CHECK(whole.pairs == reference.pairs);
    CHECK(whole.cost == reference.cost);
  }
}

TEST_CASE("sparse entry point equals the dense one on the same data", "[assign][components]") {
  std::mt19937 rng(4242);
  for (int n = 0; n < 30; ++n) {
    const Eigen::MatrixXd c = sparse_matrix(rng, 40 + n, 70 - n, 0.05, 50);
    const Assignment dense = solve_assignment(c);
    const Assignment sparse = solve_assignment(to_sparse(c));
    INFO("case " << n);
    REQUIRE(inconsistency(sparse, c).empty());
    CHECK(pairs(sparse) == pairs(dense));
    CHECK(sparse.total_cost == dense.total_cost);
  }
}

TEST_CASE("dense matrices with heavy ties equal Bellman-Ford", "[assign][components]") {
  std::mt19937 rng(99);
  for (int n = 0; n < 12; ++n) {
    const int rows = 20 + 5 * (n % 4);
    const int cols = 20 + 5 * ((n / 4) % 3);
    const Eigen::MatrixXd c = sparse_matrix(rng, rows, cols, n % 3 == 0 ? 1.0 : 0.7, 3);
    const Assignment a = solve_assignment(c);
    const Optimum reference = bellman_ford_ssp(c);
    INFO("case " << n << ": " << rows << " x " << cols);
    REQUIRE(inconsistency(a, c).empty());
    CHECK(pairs(a) == reference.pairs);
    CHECK(a.total_cost == reference.cost);
    const Optimum whole = whole_solve(c);
    CHECK(whole.pairs == reference.pairs);
    CHECK(whole.cost == reference.cost);
  }
}

TEST_CASE("a maximum matching splits rows and columns into completely assignable parts",
          "[assign][components]") {
  using agrimot::detail::MatchingPart;
  // Allowed pairs r0-c0, r1-c0, r2-c0, r2-c1, r3-c1, r3-c2, r3-c3; a maximum matching is
  // r0-c0, r2-c1, r3-c2. r0 and r1 compete for c0 (r2-c0 is in no maximum matching), c2 and c3
  // compete for r3 (r3-c1 is in none), and r2-c1 is matched by every maximum matching.
  Eigen::Matrix<double, 4, 4, Eigen::RowMajor> c;
  c << 1, inf, inf, inf,  //
      1, inf, inf, inf,   //
      1, 1, inf, inf,     //
      inf, 1, 1, 1;
  const int row_to_col[4] = {0, -1, 1, 2};
  agrimot::detail::MatchingSplit split;
  split.split(c.data(), 4, 4, row_to_col);
  std::vector<MatchingPart> row_part, col_part;
  for (int k = 0; k < 4; ++k) {
    row_part.push_back(split.row_part(k));
    col_part.push_back(split.col_part(k));
  }
  using agrimot::detail::perfect;
  using agrimot::detail::surplus_cols;
  using agrimot::detail::surplus_rows;
  CHECK(row_part == std::vector<MatchingPart>{surplus_rows, surplus_rows, perfect, surplus_cols});
  CHECK(col_part == std::vector<MatchingPart>{surplus_rows, perfect, surplus_cols, surplus_cols});
}

TEST_CASE("JvSolver answers the same with and without the gated hint", "[assign][components]") {
  // The hint only changes how a row's two cheapest columns are found (selects instead of
  // branches); integer costs make ties common, where a difference in the order of comparisons
  // would show. Every fourth matrix is square (the column reduction runs first there).
  std::mt19937 rng(4242);
  std::uniform_int_distribution<int> size(1, 24);
  agrimot::detail::JvSolver branches;
  agrimot::detail::JvSolver selects;
  for (int trial = 0; trial < 1000; ++trial) {
    int rows = size(rng);
    int cols = trial % 4 == 0 ? rows : size(rng);
    if (rows > cols) std::swap(rows, cols);
    const double density = 0.1 + 0.9 * (trial % 10) / 9.0;
    const Eigen::MatrixXd c = sparse_matrix(rng, rows, cols, density, 4);
    const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> m = c;
    std::vector<int> a(static_cast<std::size_t>(rows));
    std::vector<int> b(static_cast<std::size_t>(rows));
    const bool complete_a = branches.solve(m.data(), rows, cols, a.data(), false);
    const bool complete_b = selects.solve(m.data(), rows, cols, b.data(), true);
    CAPTURE(trial, rows, cols, density);
    CHECK(complete_a == complete_b);
    CHECK(a == b);
  }
}

TEST_CASE("JvSolver's one-row scan answers as its general path", "[assign][components]") {
  // Integer costs in [0, 3) make ties common, +inf entries make some rows have no allowed column;
  // 1 x 1 matrices take the column reduction in the general path.
  std::mt19937 rng(31);
  std::uniform_int_distribution<int> size(1, 12);
  agrimot::detail::JvSolver solver;
  for (int trial = 0; trial < 2000; ++trial) {
    const int cols = trial % 5 == 0 ? 1 : size(rng);
    const double density = 0.2 + 0.8 * (trial % 4) / 3.0;
    const Eigen::MatrixXd c = sparse_matrix(rng, 1, cols, density, 3);
    const Eigen::Matrix<double, 1, Eigen::Dynamic> m = c;
    int general = -2;
    int scan = -2;
    const bool complete_general = solver.solve(m.data(), 1, cols, &general, trial % 2 == 0);
    const bool complete_scan = agrimot::detail::JvSolver::solve_one_row(m.data(), cols, &scan);
    CAPTURE(trial, cols, density);
    CHECK(complete_general == complete_scan);
    CHECK(general == scan);
  }
}
