#pragma once
/// \file
/// The tracker's gated assignment passes, with storage kept from frame to frame.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "agrimot/assign/detail/components.hpp"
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
  /// Starts a frame with `cols` detections, no tracks, no pairs and nothing matched, keeping the
  /// pairs to `max_pairs` (>= 1) beyond which the frame is thinned (see the class).
  void reset(int cols, std::size_t max_pairs = std::numeric_limits<std::size_t>::max()) {
    cols_ = cols;
    max_pairs_ = max_pairs;
    thin_at_ = max_pairs > std::numeric_limits<std::size_t>::max() / 2
                   ? std::numeric_limits<std::size_t>::max()
                   : 2 * max_pairs;
    limited_ = false;
    bound_.clear();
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
    if (limited_) bound_.emplace_back(0, 0, std::numeric_limits<Scalar>::infinity());
    return static_cast<int>(keys_.size()) - 1;
  }
  /// A gated pair; each (row, col) at most once.
  void add(int row, int col, Scalar cost) {
    if (limited_) {
      add_beyond_limit(row, col, cost);
      return;
    }
    pairs_.emplace_back(row, col, cost);
    if (pairs_.size() >= thin_at_) thin_rows();
  }

  /// Number of rows added since reset().
  int rows() const { return static_cast<int>(keys_.size()); }

  /// One assignment among the rows and columns still unmatched, over the pairs of cost <= gate.
  void solve_pass(Scalar gate, GatePolicy policy) {
    if (!ranked_) {
      if (limited_ || pairs_.size() > max_pairs_) limit_pairs();
      rank_rows();
    }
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
    Pair() = default;
    Pair(int r, int c, Scalar x) : row(r), col(c), cost(x) {}
    int row = 0;
    int col = 0;
    Scalar cost = 0;
  };

  /// add() on a frame already beyond the limit: a pair that ranks below its track's bound is
  /// dropped at once. Out of line, like the thinning, so that add() stays small enough to be
  /// inlined into the tracker's loop over the pairs.
  [[gnu::noinline]] void add_beyond_limit(int row, int col, Scalar cost) {
    if (!nearer(Pair(row, col, cost), at(bound_, row), true)) return;
    pairs_.emplace_back(row, col, cost);
    if (pairs_.size() >= thin_at_) thin_rows();
  }

  /// While pairs are added: each track keeps its k cheapest, k from the tracks with a pair so
  /// far (no more than at the end of the frame, so k is no less than the final one).
  [[gnu::noinline, gnu::cold]] void thin_rows() {
    if (!limited_) bound_.assign(keys_.size(), Pair(0, 0, std::numeric_limits<Scalar>::infinity()));
    limited_ = true;
    keep_nearest(true, std::max<std::size_t>(1, max_pairs_ / group_pairs(true)));
    const std::size_t room = std::max<std::size_t>(max_pairs_, 1);
    thin_at_ = pairs_.size() > std::numeric_limits<std::size_t>::max() - room
                   ? std::numeric_limits<std::size_t>::max()
                   : pairs_.size() + room;
  }

  /// The degradation of a frame beyond max_pairs (see the class).
  [[gnu::noinline, gnu::cold]] void limit_pairs() {
    limited_ = true;
    std::size_t k = std::max<std::size_t>(1, max_pairs_ / group_pairs(true));
    keep_nearest(true, k);
    row_kept_.assign(pairs_.begin(), pairs_.end());
    for (;;) {
      group_pairs(false);
      keep_nearest(false, k);
      if (k == 1 || largest_component_cells() <= max_pairs_) return;
      k /= 2;
      pairs_.assign(row_kept_.begin(), row_kept_.end());
      group_pairs(true);
      keep_nearest(true, k);
    }
  }

  /// Sorts the pairs into scratch_ by row (`by_row`) or by column, group g at
  /// [offsets_[g], offsets_[g + 1]); returns the number of groups that have a pair.
  std::size_t group_pairs(bool by_row) {
    const std::size_t groups = by_row ? keys_.size() : static_cast<std::size_t>(cols_);
    const auto group_of = [by_row](const Pair& p) {
      return static_cast<std::size_t>(by_row ? p.row : p.col);
    };
    assign_with_headroom(offsets_, groups + 1, std::size_t{0});
    for (const Pair& p : pairs_) ++offsets_[group_of(p) + 1];
    std::size_t busy = 0;
    for (std::size_t g = 0; g < groups; ++g) {
      if (offsets_[g + 1] > 0) ++busy;
      offsets_[g + 1] += offsets_[g];
    }
    resize_with_headroom(scratch_, pairs_.size());
    fill_.assign(offsets_.begin(), offsets_.end() - 1);
    for (const Pair& p : pairs_) scratch_[fill_[group_of(p)]++] = p;
    return busy;
  }

  /// Whether pair a ranks before pair b of the same row (`by_row`) or column: cheaper, or as
  /// cheap with a lower column (row) or key (column).
  bool nearer(const Pair& a, const Pair& b, bool by_row) const {
    if (a.cost != b.cost) return a.cost < b.cost;
    return by_row ? a.col < b.col : at(keys_, a.row) < at(keys_, b.row);
  }

  /// Refills pairs_ from the groups of group_pairs(by_row) with each group's k cheapest pairs.
  /// A row cut down to k gets as its bound the first pair it lost: a later pair of the row that
  /// does not rank before it ranks below k, and k only decreases, so add() drops it at once.
  void keep_nearest(bool by_row, std::size_t k) {
    const auto rank = [&](const Pair& a, const Pair& b) { return nearer(a, b, by_row); };
    pairs_.clear();
    for (std::size_t g = 0; g + 1 < offsets_.size(); ++g) {
      const auto first = scratch_.begin() + static_cast<std::ptrdiff_t>(offsets_[g]);
      auto last = scratch_.begin() + static_cast<std::ptrdiff_t>(offsets_[g + 1]);
      if (static_cast<std::size_t>(last - first) > k) {
        const auto kth = first + static_cast<std::ptrdiff_t>(k);
        std::nth_element(first, kth, last, rank);
        if (by_row && !bound_.empty()) at(bound_, kth->row) = *kth;
        last = kth;
      }
      pairs_.insert(pairs_.end(), first, last);
    }
  }

  /// The most cells, rows x (columns + rows), of a connected component's dense matrix.
  std::size_t largest_component_cells() {
    components_.reset(rows(), cols_);
    for (const Pair& p : pairs_) components_.join(p.row, p.col);
    components_.group();
    std::size_t most = 0;
    for (int c = 0; c < components_.count(); ++c) {
      const auto r = static_cast<std::size_t>(components_.rows(c).size());
      most = std::max(most, r * (static_cast<std::size_t>(components_.cols(c).size()) + r));
    }
    return most;
  }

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
  std::size_t max_pairs_ = std::numeric_limits<std::size_t>::max();
  std::size_t thin_at_ = std::numeric_limits<std::size_t>::max();  ///< pairs that start thin_rows()
  bool limited_ = false;
  std::vector<Pair> pairs_;
  std::vector<std::uint64_t> keys_;  ///< per row
  std::vector<int> row_to_col_, col_to_row_;

  std::vector<std::pair<std::uint64_t, int>> by_rank_;  ///< (key, row) in key order
  std::vector<int> rank_;                               ///< per row, its place in by_rank_
  bool ranked_ = false;
  SparseSolver solver_;

  // Scratch of limit_pairs(), untouched by frames within the limit.
  std::vector<Pair> scratch_, row_kept_;
  std::vector<Pair>
      bound_;  ///< per row, once limited: the first pair it dropped (see keep_nearest)
  std::vector<std::size_t> offsets_, fill_;
  BipartiteComponents components_;
};

}  // namespace detail
}  // namespace agrimot
