#pragma once
/// \file
/// Exact minimum-cost rectangular assignment with forbidden pairs, from a dense or a sparse cost
/// matrix.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

#include "agrimot/assign/assignment.hpp"
#include "agrimot/assign/detail/components.hpp"
#include "agrimot/assign/detail/cost_check.hpp"
#include "agrimot/assign/detail/sparse_solver.hpp"
#include "agrimot/assign/detail/subproblem_solver.hpp"
#include "agrimot/assign/sparse_cost.hpp"
#include "agrimot/core/error.hpp"

namespace agrimot {
namespace detail {

/// A matrix extent as int, the index type of Assignment.
inline int checked_extent(Eigen::Index n) {
  if (n > std::numeric_limits<int>::max()) {
    throw InvalidArgument("solve_assignment: " + std::to_string(n) + " rows or columns exceed int");
  }
  return static_cast<int>(n);
}

/// Components of the allowed pairs of the row-major rows x cols matrix `c` (the caller's matrix
/// transposed when `transposed`), checking every entry on the way.
inline void join_allowed_pairs(const double* c, int rows, int cols, bool transposed,
                               BipartiteComponents& components) {
  components.reset(rows, cols);
  constexpr int block = 16;
  for (int i = 0; i < rows; ++i) {
    const double* row = c + static_cast<std::size_t>(i) * static_cast<std::size_t>(cols);
    for (int j0 = 0; j0 < cols; j0 += block) {
      const int j1 = std::min(j0 + block, cols);
      // A gated matrix is mostly +inf: a whole block of it is passed over by a test the compiler
      // vectorises, and only a block holding something else is looked at entry by entry.
      if (j1 - j0 == block && all_forbidden(row + j0, block)) continue;
      for (int j = j0; j < j1; ++j) {
        if (std::abs(row[j]) <= max_abs_cost) {
          components.join(i, j);
        } else if (row[j] != std::numeric_limits<double>::infinity()) {
          throw_invalid_cost(row[j], transposed ? j : i, transposed ? i : j);
        }
      }
    }
  }
  components.group();
}

/// Solves the row-major rows x cols matrix `c` (rows <= cols; the caller's matrix transposed when
/// `transposed`). Without forbidden pairs it is one sub-problem; with them, each connected
/// component of the allowed pairs is one, so gated scenes cost far less than dense ones.
inline Assignment solve_oriented_dense(const double* c, int rows, int cols, bool transposed) {
  SubproblemSolver solver;
  solver.reset(rows, cols);
  if (all_ordinary(c, static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols))) {
    solver.solve_oriented(c, {nullptr, rows}, {nullptr, cols}, false, false);
    return solver.finish(transposed);
  }
  BipartiteComponents components;
  join_allowed_pairs(c, rows, cols, transposed, components);
  for (int k = 0; k < components.count(); ++k) {
    const IndexSpan sub_rows = components.rows(k);
    const IndexSpan sub_cols = components.cols(k);
    solver.solve(sub_rows, sub_cols, false, [&](const SubMatrix& sub) {
      for (int a = 0; a < sub_rows.size(); ++a) {
        const double* row =
            c + static_cast<std::size_t>(sub_rows[a]) * static_cast<std::size_t>(cols);
        for (int b = 0; b < sub_cols.size(); ++b) sub(a, b) = row[sub_cols[b]];
      }
    });
  }
  return solver.finish(transposed);
}

}  // namespace detail

/// Minimum-cost assignment of the rows of `cost` to its columns, any shape (0 x k and k x 0
/// too); +inf marks a forbidden pair. When forbidden pairs rule out assigning every row (or every
/// column, whichever is fewer), the answer is a maximum-cardinality assignment of minimum cost
/// among those. Scalar may be float or double; the solve runs in double. Throws InvalidArgument
/// for NaN, -inf or |cost| > 1e300.
template <class D>
Assignment solve_assignment(const Eigen::MatrixBase<D>& cost) {
  static_assert(std::is_floating_point<typename D::Scalar>::value,
                "solve_assignment: the cost matrix must hold float or double");
  const int rows = detail::checked_extent(cost.rows());
  const int cols = detail::checked_extent(cost.cols());
  if constexpr (std::is_same<typename D::Scalar, double>::value &&
                (static_cast<int>(D::Flags) & Eigen::DirectAccessBit) != 0) {
    // Contiguous doubles stored row-major with no more rows than columns (column-major storage
    // is the row-major storage of the transpose) are solved in place, without a copy.
    const D& m = cost.derived();
    if (m.innerStride() == 1 && m.outerStride() == m.innerSize() &&
        m.outerSize() <= m.innerSize()) {
      return detail::solve_oriented_dense(m.data(), static_cast<int>(m.outerSize()),
                                          static_cast<int>(m.innerSize()), !D::IsRowMajor);
    }
  }
  const bool transposed = rows > cols;
  // The solver's layout: row-major doubles with no more rows than columns.
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> c;
  if (transposed) {
    c = cost.transpose().template cast<double>();
  } else {
    c = cost.template cast<double>();
  }
  return detail::solve_oriented_dense(c.data(), static_cast<int>(c.rows()),
                                      static_cast<int>(c.cols()), transposed);
}

/// The same assignment for a matrix given by its allowed pairs. Work and memory grow with the
/// entries and with the size of each connected component's dense sub-matrix, never with
/// rows x cols. Throws InvalidArgument for negative sizes, indices out of range, a pair listed
/// twice, and entries that solve_assignment(dense) rejects.
inline Assignment solve_assignment(const SparseCost& cost) {
  if (cost.rows < 0 || cost.cols < 0) {
    throw InvalidArgument("solve_assignment: SparseCost has a negative size");
  }
  detail::SparseSolver solver;
  solver.reset(cost.rows, cost.cols, false, cost.entries.size());
  for (const SparseCost::Entry& e : cost.entries) {
    if (e.row < 0 || e.row >= cost.rows || e.col < 0 || e.col >= cost.cols) {
      throw InvalidArgument("solve_assignment: SparseCost entry (" + std::to_string(e.row) + ", " +
                            std::to_string(e.col) + ") is outside the " +
                            std::to_string(cost.rows) + " x " + std::to_string(cost.cols) +
                            " matrix");
    }
    if (!detail::is_forbidden(e.cost, e.row, e.col)) solver.add(e.row, e.col, e.cost);
  }
  solver.solve();
  return solver.finish();
}

}  // namespace agrimot
