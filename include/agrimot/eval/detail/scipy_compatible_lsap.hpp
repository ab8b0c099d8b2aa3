#pragma once
/// \file
/// A linear sum assignment solver that returns exactly the matching SciPy's
/// scipy.optimize.linear_sum_assignment returns, ties included, so that evaluation metrics
/// computed the way TrackEval computes them come out identical.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "agrimot/core/error.hpp"

namespace agrimot {
namespace detail {

/// Minimum-cost assignment of a dense matrix by the shortest augmenting path method of
/// Crouse (IEEE TAES 52(4), 2016), with the order of operations and the tie-breaking of
/// SciPy's solver (scipy/optimize/rectangular_lsap as in SciPy 1.10; verified against 1.10.1),
/// so that among several optimal assignments it picks the one SciPy picks:
///
/// - a matrix with more rows than columns is solved transposed;
/// - rows are added one at a time in order, each by a Dijkstra search over the columns with
///   reduced costs ((d + c(i, j)) - u(i)) - v(j) in double, evaluated in that order;
/// - the columns still to scan are kept in a list that starts in decreasing index order, and
///   the column a step settles is removed by moving the list's last entry into its place;
/// - among the columns of least path cost a step settles the first one of the list, unless
///   unassigned ones are among them: then the last unassigned one of the list;
/// - a column's shortest path is replaced only by a strictly shorter one.
///
/// Buffers are kept from solve to solve, so repeated small problems do not allocate.
class ScipyCompatibleLsap {
 public:
  /// Assigns the rows of `cost` to its columns at least total cost: min(rows, cols) pairs.
  /// Throws InvalidArgument for a non-finite entry, NumericalError if the path costs overflow.
  void solve(const Eigen::Ref<const Eigen::MatrixXd>& cost) {
    const auto rows = static_cast<std::size_t>(cost.rows());
    const auto cols = static_cast<std::size_t>(cost.cols());
    row_to_col_.assign(rows, -1);
    if (rows == 0 || cols == 0) return;
    const bool transposed = cols < rows;
    load(cost, transposed);
    for (std::size_t row = 0; row < nr_; ++row) {
      double min_val = 0;
      const std::size_t sink = shortest_path(row, min_val);
      update_duals(row, min_val);
      augment(row, sink);
    }
    for (std::size_t i = 0; i < nr_; ++i) {
      const std::size_t j = col_for_row_[i];
      if (transposed) {
        row_to_col_[j] = static_cast<int>(i);
      } else {
        row_to_col_[i] = static_cast<int>(j);
      }
    }
  }

  /// Column of each row after solve(), -1 for a row left unassigned (only when rows > cols).
  const std::vector<int>& row_to_col() const { return row_to_col_; }

 private:
  [[noreturn]] static void throw_non_finite(std::size_t i, std::size_t j) {
    throw InvalidArgument("assignment: non-finite cost at (" + std::to_string(i) + ", " +
                          std::to_string(j) + ")");
  }

  static constexpr std::size_t none = std::numeric_limits<std::size_t>::max();

  // Copies `cost` (transposed if asked) row-major and resets the solver state.
  void load(const Eigen::Ref<const Eigen::MatrixXd>& cost, bool transposed) {
    nr_ = static_cast<std::size_t>(transposed ? cost.cols() : cost.rows());
    nc_ = static_cast<std::size_t>(transposed ? cost.rows() : cost.cols());
    cost_.resize(nr_ * nc_);
    const auto rows = static_cast<std::size_t>(cost.rows());
    const std::size_t row_step = transposed ? 1 : nc_;  // distance in cost_ of (i, j), (i + 1, j)
    const std::size_t col_step = transposed ? nc_ : 1;
    for (Eigen::Index j = 0; j < cost.cols(); ++j) {
      const double* in = cost.data() + j * cost.outerStride();
      double* out = cost_.data() + static_cast<std::size_t>(j) * col_step;
      for (std::size_t i = 0; i < rows; ++i, out += row_step) {
        if (!std::isfinite(in[i])) throw_non_finite(i, static_cast<std::size_t>(j));
        *out = in[i];
      }
    }
    u_.assign(nr_, 0.0);
    v_.assign(nc_, 0.0);
    col_for_row_.assign(nr_, none);
    row_for_col_.assign(nc_, none);
    path_.assign(nc_, none);
    path_cost_.resize(nc_);
    remaining_.resize(nc_);
    visited_rows_.reserve(nr_);
    settled_cols_.reserve(nc_);
  }

  // Dijkstra search from the free row `row` to an unassigned column, the sink, which it
  // returns; min_val receives the sink's path cost.
  std::size_t shortest_path(std::size_t row, double& min_val) {
    for (std::size_t k = 0; k < nc_; ++k) remaining_[k] = nc_ - 1 - k;
    std::size_t num_remaining = nc_;
    std::fill(path_cost_.begin(), path_cost_.end(), std::numeric_limits<double>::infinity());
    visited_rows_.clear();
    settled_cols_.clear();
    min_val = 0;
    std::size_t i = row;
    for (;;) {
      visited_rows_.push_back(i);
      const double* c = cost_.data() + i * nc_;
      const double ui = u_[i];
      std::size_t best = none;
      double lowest = std::numeric_limits<double>::infinity();
      for (std::size_t k = 0; k < num_remaining; ++k) {
        const std::size_t j = remaining_[k];
        const double r = min_val + c[j] - ui - v_[j];
        if (r < path_cost_[j]) {
          path_[j] = i;
          path_cost_[j] = r;
        }
        if (path_cost_[j] < lowest || (path_cost_[j] == lowest && row_for_col_[j] == none)) {
          lowest = path_cost_[j];
          best = k;
        }
      }
      if (!(lowest < std::numeric_limits<double>::infinity())) {
        throw NumericalError("assignment: path costs overflow; the costs are too large");
      }
      min_val = lowest;
      const std::size_t j = remaining_[best];
      settled_cols_.push_back(j);
      remaining_[best] = remaining_[--num_remaining];
      if (row_for_col_[j] == none) return j;
      i = row_for_col_[j];
    }
  }

  // Each dual changes on its own, so the order of the updates does not matter.
  void update_duals(std::size_t row, double min_val) {
    u_[row] += min_val;
    for (std::size_t k = 1; k < visited_rows_.size(); ++k) {
      const std::size_t i = visited_rows_[k];
      u_[i] += min_val - path_cost_[col_for_row_[i]];
    }
    for (const std::size_t j : settled_cols_) v_[j] -= min_val - path_cost_[j];
  }

  // Flips the assignment along the path from `row` to `sink`.
  void augment(std::size_t row, std::size_t sink) {
    std::size_t j = sink;
    for (;;) {
      const std::size_t i = path_[j];
      row_for_col_[j] = i;
      std::swap(col_for_row_[i], j);
      if (i == row) return;
    }
  }

  std::size_t nr_ = 0;  // rows of the oriented problem (nr_ <= nc_)
  std::size_t nc_ = 0;
  std::vector<double> cost_;   // oriented, row-major
  std::vector<double> u_, v_;  // dual variables of rows and columns
  std::vector<std::size_t> col_for_row_, row_for_col_;
  std::vector<std::size_t> path_;  // row preceding each column on the shortest paths
  std::vector<double> path_cost_;
  std::vector<std::size_t> remaining_;     // columns not yet settled, in scan order
  std::vector<std::size_t> visited_rows_;  // rows the search went through, the free one first
  std::vector<std::size_t> settled_cols_;
  std::vector<int> row_to_col_;
};

}  // namespace detail
}  // namespace agrimot
