#pragma once
/// \file
/// The tracker's gated assignment passes, with storage kept from frame to frame.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "agrimot/assign/detail/sparse_solver.hpp"
#include "agrimot/core/detail/int_index.hpp"
#include "agrimot/core/detail/vector_headroom.hpp"
#include "agrimot/track/gate_policy.hpp"

namespace agrimot {
namespace detail {

/// Assignment passes between the tracks and detections of one frame over the pairs the gate lets
/// through. Each pass gives exactly what solve_assignment(SparseCost) gives on the problem the
/// tracker poses: tracks as rows in id order, detections as columns, and under
/// GatePolicy::unassigned_cost every cost lowered by the gate and one zero-cost column per track
/// after the detections. Here the rows are only the tracks with a gated pair, ranked by id: a
/// track without one stays unmatched either way, and leaving rows with no pair out changes no
/// connected component of the pairs, nor the order of the rows within one, so SparseSolver (the
/// work of solve_assignment(SparseCost)) poses and solves the same sub-problems. The zero-cost
/// columns are its own columns. Storage persists, so a frame like earlier ones allocates
/// nothing.
template <class Scalar>
class GatedAssignment {
 public:
  /// Starts a frame with `cols` detections, no tracks, no pairs and nothing matched.
  void reset(int cols) {
    cols_ = cols;
    pairs_.clear();
    keys_.clear();
    row_to_col_.clear();
    ranked_ = false;
    assign_with_headroom(col_to_row_, static_cast<std::size_t>(cols), -1);
  }

  /// Adds a track, `key` giving its place in id order; returns its row.
  int add_row(std::uint64_t key) {
    keys_.push_back(key);
    row_to_col_.push_back(-1);
    return static_cast<int>(keys_.size()) - 1;
  }
  /// A gated pair; each (row, col) at most once.
  void add(int row, int col, Scalar cost) { pairs_.emplace_back(row, col, cost); }

  /// Number of rows added since reset().
  int rows() const { return static_cast<int>(keys_.size()); }

  /// One assignment among the rows and columns still unmatched, over the pairs of cost <= gate.
  void solve_pass(Scalar gate, GatePolicy policy) {
    if (!ranked_) rank_rows();
    const bool own_columns = policy == GatePolicy::unassigned_cost;
    const Scalar shift = own_columns ? gate : Scalar(0);
    solver_.reset(rows(), cols_, own_columns, pairs_.size());
    for (const Pair& p : pairs_) {
      if (p.cost <= gate && at(row_to_col_, p.row) == -1 && at(col_to_row_, p.col) == -1) {
        solver_.add(at(rank_, p.row), p.col, static_cast<double>(p.cost - shift));
      }
    }
    solver_.solve();
    for (int k = 0; k < solver_.assigned_count(); ++k) {
      const auto [rank, col] = solver_.assigned(k);
      const int row = at(by_rank_, rank).second;
      at(row_to_col_, row) = col;
      at(col_to_row_, col) = row;
    }
  }

  /// The column matched to a row, or -1.
  int row_to_col(int row) const { return at(row_to_col_, row); }
  /// The row matched to a column, or -1.
  int col_to_row(int col) const { return at(col_to_row_, col); }

 private:
  /// A gated pair, constructed in place.
  struct Pair {
    Pair(int r, int c, Scalar x) : row(r), col(c), cost(x) {}
    int row;
    int col;
    Scalar cost;
  };

  /// Each row's rank in key order, once per frame: both passes use it.
  void rank_rows() {
    const int n = rows();
    by_rank_.clear();
    for (int x = 0; x < n; ++x) by_rank_.emplace_back(at(keys_, x), x);
    if (n > 64) {
      std::sort(by_rank_.begin(), by_rank_.end());
    } else {
      // The tracker adds the rows of a small world model in slot order, which is nearly id
      // order: each row out of place moves into it, and the test of the others is well
      // predicted where a general sort's are not.
      for (auto it = by_rank_.begin(); it != by_rank_.end(); ++it) {
        if (it != by_rank_.begin() && *it < *(it - 1)) {
          std::rotate(std::upper_bound(by_rank_.begin(), it, *it), it, it + 1);
        }
      }
    }
    resize_with_headroom(rank_, by_rank_.size());
    for (int k = 0; k < n; ++k) at(rank_, at(by_rank_, k).second) = k;
    ranked_ = true;
  }

  int cols_ = 0;
  std::vector<Pair> pairs_;
  std::vector<std::uint64_t> keys_;  ///< per row
  std::vector<int> row_to_col_, col_to_row_;

  std::vector<std::pair<std::uint64_t, int>> by_rank_;  ///< (key, row) in key order
  std::vector<int> rank_;                               ///< per row, its place in by_rank_
  bool ranked_ = false;
  SparseSolver solver_;
};

}  // namespace detail
}  // namespace agrimot
