#include "agrimot/assign/solve_assignment.hpp"

#include <Eigen/Core>
#include <catch2/catch.hpp>
#include <limits>

#include "agrimot/core/error.hpp"
#include "reference_assignment.hpp"

using agrimot::Assignment;
using agrimot::InvalidArgument;
using agrimot::solve_assignment;
using agrimot::SparseCost;
using agrimot_test::inconsistency;
using agrimot_test::inf;
using Catch::Matchers::Contains;

TEST_CASE("empty matrices assign nothing at no cost", "[assign]") {
  const Assignment none = solve_assignment(Eigen::MatrixXd(0, 0));
  CHECK(none.row_to_col.empty());
  CHECK(none.col_to_row.empty());
  CHECK(none.total_cost == 0.0);

  const Assignment zero_rows = solve_assignment(Eigen::MatrixXd(0, 4));
  CHECK(zero_rows.row_to_col.empty());
  CHECK(zero_rows.col_to_row == std::vector<int>(4, -1));
  CHECK(zero_rows.total_cost == 0.0);

  const Assignment zero_cols = solve_assignment(Eigen::MatrixXf(3, 0));
  CHECK(zero_cols.row_to_col == std::vector<int>(3, -1));
  CHECK(zero_cols.col_to_row.empty());
  CHECK(zero_cols.total_cost == 0.0);
}

TEST_CASE("a 1 x 1 matrix assigns its only pair unless it is forbidden", "[assign]") {
  Eigen::MatrixXd c(1, 1);
  c << -2.5;
  const Assignment a = solve_assignment(c);
  CHECK(a.row_to_col == std::vector<int>{0});
  CHECK(a.col_to_row == std::vector<int>{0});
  CHECK(a.total_cost == -2.5);

  c << inf;
  const Assignment f = solve_assignment(c);
  CHECK(f.row_to_col == std::vector<int>{-1});
  CHECK(f.col_to_row == std::vector<int>{-1});
  CHECK(f.total_cost == 0.0);
}

TEST_CASE("float input: 3 x 3 optimum found by listing all six permutations", "[assign]") {
  // Permutation costs: (0,1,2) 6, (0,2,1) 11, (1,0,2) 5, (1,2,0) 9, (2,0,1) 7, (2,1,0) 6.
  Eigen::Matrix3f c;
  c << 4, 1, 3, 2, 0, 5, 3, 2, 2;
  const Assignment a = solve_assignment(c);
  CHECK(a.row_to_col == std::vector<int>{1, 0, 2});
  CHECK(a.col_to_row == std::vector<int>{1, 0, 2});
  CHECK(a.total_cost == 5.0);
}

TEST_CASE("float entries are summed exactly as doubles", "[assign]") {
  Eigen::Matrix2f c;
  c << 0.1f, 5.0f, 5.0f, 0.2f;
  const Assignment a = solve_assignment(c);
  CHECK(a.row_to_col == std::vector<int>{0, 1});
  CHECK(a.total_cost == static_cast<double>(0.1f) + static_cast<double>(0.2f));
}

TEST_CASE("rectangular matrices leave the surplus side unassigned", "[assign]") {
  // Row 0 can take column 0 (1) or 2 (2); row 1 column 1 (1) or 2 (0). Best: 1 + 0.
  Eigen::MatrixXd wide(2, 3);
  wide << 1, 9, 2, 9, 1, 0;
  const Assignment a = solve_assignment(wide);
  CHECK(a.row_to_col == std::vector<int>{0, 2});
  CHECK(a.col_to_row == std::vector<int>{0, -1, 1});
  CHECK(a.total_cost == 1.0);

  const Assignment t = solve_assignment(wide.transpose());
  CHECK(t.row_to_col == std::vector<int>{0, -1, 1});
  CHECK(t.col_to_row == std::vector<int>{0, 2});
  CHECK(t.total_cost == 1.0);
}

TEST_CASE("a row with no augmenting path does not keep a worse pair", "[assign]") {
  // Rows r1, r2 and one column c: processing r1 first and skipping r2 would cost 10.
  Eigen::MatrixXd one_col(2, 1);
  one_col << 10, 1;
  const Assignment a = solve_assignment(one_col);
  CHECK(a.row_to_col == std::vector<int>{-1, 0});
  CHECK(a.col_to_row == std::vector<int>{1});
  CHECK(a.total_cost == 1.0);

  // Inside a 3 x 3 component: c1 and c2 reach only r2, so at most two pairs exist. The two-pair
  // assignments are r0-c0 + r2-c1 (13), r0-c0 + r2-c2 (14), r1-c0 + r2-c1 (4), r1-c0 + r2-c2 (5).
  Eigen::MatrixXd square(3, 3);
  square << 10, inf, inf, 1, inf, inf, 5, 3, 4;
  const Assignment b = solve_assignment(square);
  CHECK(b.row_to_col == std::vector<int>{-1, 0, 1});
  CHECK(b.total_cost == 4.0);
  CHECK(inconsistency(b, square).empty());
  // The same in row-major storage, which the solver reads with rows and columns the other way.
  const Assignment r = solve_assignment(Eigen::Matrix<double, 3, 3, Eigen::RowMajor>(square));
  CHECK(r.row_to_col == std::vector<int>{-1, 0, 1});
  CHECK(r.total_cost == 4.0);
}

TEST_CASE("forbidden pairs are never assigned", "[assign]") {
  // The cheap diagonal is forbidden; the only complete assignment is the anti-diagonal.
  Eigen::Matrix2d c;
  c << inf, 7, 8, inf;
  const Assignment a = solve_assignment(c);
  CHECK(a.row_to_col == std::vector<int>{1, 0});
  CHECK(a.total_cost == 15.0);

  const Assignment none = solve_assignment(Eigen::MatrixXd::Constant(3, 4, inf));
  CHECK(none.row_to_col == std::vector<int>(3, -1));
  CHECK(none.col_to_row == std::vector<int>(4, -1));
  CHECK(none.total_cost == 0.0);
}

TEST_CASE("structured matrices with optima known in closed form", "[assign]") {
  const int n = 40;
  // c(i,j) = i + j: every complete assignment costs sum(i) + sum(j) = n (n - 1).
  Eigen::MatrixXd sum(n, n);
  // c(i,j) = |i - j|: the identity costs 0 and nothing is negative.
  Eigen::MatrixXd distance(n, n);
  // c(i,j) = -i j: by the rearrangement inequality the identity is best, -sum(i^2).
  Eigen::MatrixXd product(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      sum(i, j) = i + j;
      distance(i, j) = std::abs(i - j);
      product(i, j) = -i * j;
    }
  }
  CHECK(solve_assignment(sum).total_cost == n * (n - 1));
  CHECK(solve_assignment(distance).total_cost == 0.0);
  CHECK(solve_assignment(product).total_cost == -(n - 1) * n * (2 * n - 1) / 6.0);
  const Assignment equal = solve_assignment(Eigen::MatrixXd::Constant(n, n + 5, 3.0));
  CHECK(equal.total_cost == 3.0 * n);
  CHECK(inconsistency(equal, Eigen::MatrixXd::Constant(n, n + 5, 3.0)).empty());
}

TEST_CASE("row-major matrices and expressions are accepted", "[assign]") {
  Eigen::Matrix<double, 2, 3, Eigen::RowMajor> c;
  c << 5, 1, 4, 2, 6, 3;
  const Assignment a = solve_assignment(c);
  CHECK(a.row_to_col == std::vector<int>{1, 0});
  CHECK(a.total_cost == 3.0);
  const Assignment b = solve_assignment(2.0 * c.block(0, 1, 2, 2));  // [[2, 8], [12, 6]]
  CHECK(b.row_to_col == std::vector<int>{0, 1});
  CHECK(b.total_cost == 8.0);
}

TEST_CASE("every storage layout gives the same answer", "[assign]") {
  // Every row is cheapest at column 0; one row takes it and the others their second choice:
  // r0 -> 1 + 3 + 4 = 8, r1 -> 2 + 1 + 4 = 7, r2 -> 2 + 3 + 1 = 6 (anything else uses a 9).
  Eigen::MatrixXd c(3, 4);
  c << 1, 2, 9, 9, 1, 9, 3, 9, 1, 9, 9, 4;
  const std::vector<int> row_to_col{1, 2, 0};
  const std::vector<int> col_to_row{2, 0, 1, -1};
  const auto check = [&](const Assignment& a, bool transposed) {
    CHECK(a.row_to_col == (transposed ? col_to_row : row_to_col));
    CHECK(a.col_to_row == (transposed ? row_to_col : col_to_row));
    CHECK(a.total_cost == 6.0);
  };
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  check(solve_assignment(c), false);                               // column-major, copied
  check(solve_assignment(Eigen::MatrixXd(c.transpose())), true);   // column-major, in place
  check(solve_assignment(RowMajor(c)), false);                     // row-major, in place
  check(solve_assignment(RowMajor(c.transpose())), true);          // row-major, copied
  check(solve_assignment(c.cast<float>()), false);                 // float expression
  Eigen::MatrixXd padded = Eigen::MatrixXd::Constant(5, 4, -1.0);  // strided view
  padded.topRows(3) = c;
  const Eigen::Map<const Eigen::MatrixXd, 0, Eigen::OuterStride<>> view(padded.data(), 3, 4,
                                                                        Eigen::OuterStride<>(5));
  check(solve_assignment(view), false);
}

TEST_CASE("NaN, -inf and overflowing costs are rejected", "[assign]") {
  Eigen::MatrixXd c = Eigen::MatrixXd::Zero(2, 3);
  c(1, 2) = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_AS(solve_assignment(c), InvalidArgument);
  CHECK_THROWS_WITH(solve_assignment(c), Contains("cost(1, 2)") && Contains("NaN"));
  CHECK_THROWS_WITH(solve_assignment(c.transpose()), Contains("cost(2, 1)"));
  c(1, 2) = -inf;
  CHECK_THROWS_AS(solve_assignment(c), InvalidArgument);
  c(1, 2) = 1e301;
  CHECK_THROWS_AS(solve_assignment(c), InvalidArgument);
  Eigen::Matrix2f f = Eigen::Matrix2f::Zero();
  f(0, 1) = -std::numeric_limits<float>::infinity();
  CHECK_THROWS_AS(solve_assignment(f), InvalidArgument);
}

TEST_CASE("a bad cost among forbidden pairs is found wherever it lies in a row", "[assign]") {
  // Rows of 40 columns: two whole blocks of 16 and a tail of 8, so a bad entry can sit inside a
  // block of +inf, at its edge or in the tail.
  for (const int col : {0, 15, 16, 20, 31, 32, 39}) {
    for (const double bad : {std::numeric_limits<double>::quiet_NaN(), -inf, 2e300}) {
      Eigen::MatrixXd c = Eigen::MatrixXd::Constant(3, 40, inf);
      c(0, 5) = 1.0;
      c(2, 33) = 2.0;
      c(1, col) = bad;
      CHECK_THROWS_WITH(solve_assignment(c), Contains("cost(1, " + std::to_string(col) + ")"));
    }
  }
  Eigen::MatrixXd c = Eigen::MatrixXd::Constant(3, 40, inf);
  c(0, 17) = 1.0;
  c(1, 39) = 2.0;
  c(2, 3) = 3.0;
  const Assignment a = solve_assignment(c);
  CHECK(a.row_to_col == std::vector<int>{17, 39, 3});
  CHECK(a.total_cost == 6.0);
}

TEST_CASE("sparse entry point: unlisted pairs are forbidden", "[assign]") {
  // 100,000 tracks against 3 detections; only four pairs are gated in.
  SparseCost c;
  c.rows = 100000;
  c.cols = 3;
  c.entries = {{7, 0, 2.0}, {99999, 0, 1.0}, {99999, 2, 5.0}, {50, 1, inf}, {42, 1, 0.5}};
  const Assignment a = solve_assignment(c);
  REQUIRE(a.row_to_col.size() == 100000);
  CHECK(a.col_to_row == std::vector<int>{7, 42, 99999});
  CHECK(a.row_to_col[50] == -1);
  CHECK(a.total_cost == 2.0 + 0.5 + 5.0);

  const Assignment none = solve_assignment(SparseCost{4, 2, {}});
  CHECK(none.row_to_col == std::vector<int>(4, -1));
  CHECK(none.col_to_row == std::vector<int>(2, -1));
}

TEST_CASE("sparse entry point rejects malformed input", "[assign]") {
  CHECK_THROWS_AS(solve_assignment(SparseCost{-1, 2, {}}), InvalidArgument);
  CHECK_THROWS_AS(solve_assignment(SparseCost{2, 2, {{2, 0, 1.0}}}), InvalidArgument);
  CHECK_THROWS_AS(solve_assignment(SparseCost{2, 2, {{0, -1, 1.0}}}), InvalidArgument);
  CHECK_THROWS_AS(solve_assignment(SparseCost{2, 2, {{0, 0, -inf}}}), InvalidArgument);
  CHECK_THROWS_AS(
      solve_assignment(SparseCost{2, 2, {{0, 0, std::numeric_limits<double>::quiet_NaN()}}}),
      InvalidArgument);
  CHECK_THROWS_WITH(solve_assignment(SparseCost{3, 2, {{1, 0, 1.0}, {2, 1, 1.0}, {1, 0, 3.0}}}),
                    Contains("(1, 0) twice"));
}
