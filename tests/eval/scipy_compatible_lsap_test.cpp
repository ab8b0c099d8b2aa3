// The SciPy-compatible assignment solver on problems with several optimal assignments. Each
// expected assignment is traced by hand through the algorithm of SciPy's rectangular_lsap
// (columns scanned from the list n-1, ..., 0; a settled column replaced in the list by the last
// entry; among least path costs the first of the list, or the last unassigned one), and agrees
// with scipy.optimize.linear_sum_assignment of SciPy 1.10.1.
#include <catch2/catch.hpp>

#include <Eigen/Core>
#include <limits>
#include <vector>

#include "agrimot/core/error.hpp"
#include "agrimot/eval/detail/scipy_compatible_lsap.hpp"

using agrimot::detail::ScipyCompatibleLsap;

namespace {

std::vector<int> solve(const Eigen::MatrixXd& cost) {
  ScipyCompatibleLsap lsap;
  lsap.solve(cost);
  return lsap.row_to_col();
}

Eigen::MatrixXd matrix(Eigen::Index rows, Eigen::Index cols, std::vector<double> values) {
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index i = 0; i < rows; ++i) {
    for (Eigen::Index j = 0; j < cols; ++j)
      m(i, j) = values[static_cast<std::size_t>(i * cols + j)];
  }
  return m;
}

}  // namespace

TEST_CASE("SciPy LSAP: a constant matrix gives the identity", "[eval][lsap]") {
  // Every row sees equal path costs; the last unassigned column of the list n-1, ..., 0 is the
  // lowest-numbered free one.
  CHECK(solve(Eigen::MatrixXd::Zero(3, 3)) == std::vector<int>{0, 1, 2});
  CHECK(solve(Eigen::MatrixXd::Zero(2, 3)) == std::vector<int>{0, 1});
}

TEST_CASE("SciPy LSAP: among equal free columns the lowest index wins", "[eval][lsap]") {
  // Row 0 of [[3, 3, 5]]: list 2, 1, 0 gives 5, then 3 (new least), then 3 again, unassigned.
  CHECK(solve(matrix(1, 3, {3, 3, 5})) == std::vector<int>{0});
  // [[0, 5, 0], [0, 9, 0]]: row 0 takes column 0 (the last free 0 of the list); row 1 then
  // meets column 2 first at 0, and column 0, also 0, is taken. [2, 0] would cost as little.
  CHECK(solve(matrix(2, 3, {0, 5, 0, 0, 9, 0})) == std::vector<int>{0, 2});
}

TEST_CASE("SciPy LSAP: a path cost that only ties keeps its earlier row", "[eval][lsap]") {
  // [[1, 2], [1, 2]]: row 0 takes column 0 (u0 = 1). Row 1 reaches column 0 at 1 (taken, so it
  // continues from row 0) and column 1 at 2; from row 0, column 1 costs 1 + 2 - 1 - 0 = 2, not
  // less, so column 1 stays reached from row 1: [0, 1]. [1, 0] is optimal too.
  CHECK(solve(matrix(2, 2, {1, 2, 1, 2})) == std::vector<int>{0, 1});
  // [[2, 1], [2, 1]]: row 0 takes column 1; row 1 ends at column 0 reached from itself: [1, 0].
  CHECK(solve(matrix(2, 2, {2, 1, 2, 1})) == std::vector<int>{1, 0});
}

TEST_CASE("SciPy LSAP: among equal taken columns the first of the list wins", "[eval][lsap]") {
  // Rows 0 and 1 take columns 0 and 1 at cost 0. Row 2 reaches columns 1 and 0 at 0 (both
  // taken; column 1 comes first in the list 2, 1, 0) and continues from row 1, which reaches
  // column 2 at 1; from row 0 column 2 costs 1 again, not less. So row 1 moves to column 2 and
  // row 2 gets column 1. [2, 1, 0] costs 1 as well.
  CHECK(solve(matrix(3, 3, {0, 9, 1, 9, 0, 1, 0, 0, 9})) == std::vector<int>{0, 2, 1});
}

TEST_CASE("SciPy LSAP: more rows than columns are solved transposed", "[eval][lsap]") {
  CHECK(solve(Eigen::MatrixXd::Zero(3, 2)) == std::vector<int>{0, 1, -1});
  CHECK(solve(matrix(3, 1, {5, 5, 5})) == std::vector<int>{0, -1, -1});
  // Transposed, [5, 3, 3] is scanned as column 2 (3), column 1 (3, free): row 1 wins.
  CHECK(solve(matrix(3, 1, {5, 3, 3})) == std::vector<int>{-1, 0, -1});
}

TEST_CASE("SciPy LSAP: the sign of a zero cost does not matter", "[eval][lsap]") {
  CHECK(solve(matrix(1, 2, {-0.0, 0.0})) == std::vector<int>{0});
  CHECK(solve(matrix(1, 2, {0.0, -0.0})) == std::vector<int>{0});
}

TEST_CASE("SciPy LSAP: a unique optimum is found", "[eval][lsap]") {
  // Optimum 1 + 2 + 1 = 4 (row 0 -> 1, row 1 -> 0, row 2 -> 2), every other assignment >= 5.
  CHECK(solve(matrix(3, 3, {4, 1, 3, 2, 5, 6, 3, 2, 1})) == std::vector<int>{1, 0, 2});
}

TEST_CASE("SciPy LSAP: empty problems and reuse", "[eval][lsap]") {
  ScipyCompatibleLsap lsap;
  lsap.solve(Eigen::MatrixXd::Zero(0, 4));
  CHECK(lsap.row_to_col().empty());
  lsap.solve(Eigen::MatrixXd::Zero(2, 0));
  CHECK(lsap.row_to_col() == std::vector<int>{-1, -1});
  lsap.solve(matrix(2, 2, {2, 1, 2, 1}));
  CHECK(lsap.row_to_col() == std::vector<int>{1, 0});
  lsap.solve(Eigen::MatrixXd::Zero(3, 3));
  CHECK(lsap.row_to_col() == std::vector<int>{0, 1, 2});
}

TEST_CASE("SciPy LSAP: non-finite costs are rejected", "[eval][lsap]") {
  ScipyCompatibleLsap lsap;
  CHECK_THROWS_AS(lsap.solve(matrix(1, 2, {0, std::numeric_limits<double>::quiet_NaN()})),
                  agrimot::InvalidArgument);
  CHECK_THROWS_AS(lsap.solve(matrix(2, 1, {std::numeric_limits<double>::infinity(), 0})),
                  agrimot::InvalidArgument);
}
