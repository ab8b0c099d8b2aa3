#pragma once
/// \file
/// The tracker's gated assignment passes, with storage kept from frame to frame.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "agrimot/assign/detail/jv_solver.hpp"
#include "agrimot/assign/detail/matching_parts.hpp"
#include "agrimot/track/detail/bits.hpp"
#include "agrimot/track/detail/room.hpp"
#include "agrimot/track/gate_policy.hpp"

namespace agrimot {
namespace detail {

/// Assignment passes between the tracks and detections of one frame over the pairs the gate lets
/// through. Each pass gives exactly what solve_assignment(SparseCost) gives on the problem the
/// tracker poses: tracks as rows in id order, detections as columns, and under
/// GatePolicy::unassigned_cost every cost lowered by the gate and one zero-cost column per track
/// after the detections. Here the rows are only the tracks with a gated pair (a track without
/// one stays unmatched either way), and each connected component of the pairs is solved on its
/// own with its rows in id order and its columns in index order, as solve_assignment orders them:
/// each sub-problem is the same matrix and gets the same answer (a component that cannot be
/// assigned completely, possible under GatePolicy::forbid, is split as solve_assignment splits
/// it). Storage persists, so a frame like earlier ones allocates nothing.
template <class Scalar>
class GatedAssignment {
 public:
  /// Starts a frame with `cols` detections, no tracks, no pairs and nothing matched.
  void reset(int cols) {
    rows_ = 0;
    cols_ = cols;
    pairs_.clear();
    key_.clear();
    row_match_.clear();
    rows_sorted_ = false;
    assign_with_room(col_match_, static_cast<std::size_t>(cols), -1);
  }

  /// Adds a track, `key` giving its place in id order; returns its row.
  int add_row(std::uint64_t key) {
    key_.push_back(key);
    row_match_.push_back(-1);
    return rows_++;
  }
  /// A gated pair; each (row, col) at most once.
  void add(int row, int col, Scalar cost) {
    // Stored member by member: a Pair built whole and copied in is read back as one 16-byte
    // load from three smaller stores, which the store buffer cannot forward.
    Pair& p = pairs_.emplace_back();
    p.row = row;
    p.col = col;
    p.cost = cost;
  }

  int rows() const { return rows_; }

  /// One assignment among the rows and columns still unmatched, over the pairs of cost <= gate.
  void solve_pass(Scalar gate, GatePolicy policy) {
    const bool dummies = policy == GatePolicy::unassigned_cost;
    resize_with_room(active_, pairs_.size());
    std::size_t n = 0;
    for (std::size_t t = 0; t < pairs_.size(); ++t) {
      const Pair& p = pairs_[t];
      if (p.cost <= gate && row_match_[p.row] == -1 && col_match_[p.col] == -1) {
        active_[n++] = static_cast<int>(t);
      }
    }
    active_.resize(n);
    if (n == 0) return;
    group_components();
    for (int k = 0; k < count_; ++k) solve_component(k, dummies ? gate : Scalar(0), dummies);
  }

  /// The column matched to a row, or -1.
  int col_of(int row) const { return row_match_[row]; }
  /// The row matched to a column, or -1.
  int row_of(int col) const { return col_match_[col]; }

 private:
  struct Pair {
    int row;
    int col;
    Scalar cost;
  };

  int find(int x) {
    while (parent_[x] != x) {
      parent_[x] = parent_[parent_[x]];
      x = parent_[x];
    }
    return x;
  }

  /// Components of the active pairs over the nodes rows (0 .. rows-1) and columns (rows ..):
  /// each component's rows in key order, its columns in index order and its pairs, in flat
  /// arrays (counting sort by component), and each node's place among its component's rows or
  /// columns in local_.
  void group_components() {
    if (!rows_sorted_) sort_rows();
    resize_with_room(local_, static_cast<std::size_t>(rows_ + cols_));
    if (rows_ <= 64) {
      merge_masks();
      if (row_sets_.size() == 1) {
        group_one(row_sets_.front());
        return;
      }
      parents_from_masks();
    } else {
      join_by_union_find();
    }
    label_components();
  }

  /// group_components() for one component, the common case under the paper model, whose rows
  /// are the mask `rows` and whose columns are those of col_rows_ with a row: no labels, and the
  /// component owns every active pair as they are.
  void group_one(std::uint64_t rows) {
    count_ = 1;
    component_rows_.clear();
    component_cols_.clear();
    for (const auto& key_row : row_order_) {
      const int x = key_row.second;
      if (((rows >> x) & 1U) == 0) continue;
      local_[x] = static_cast<int>(component_rows_.size());
      component_rows_.push_back(x);
    }
    for (int c = 0; c < cols_; ++c) {
      if (col_rows_[c] == 0) continue;
      local_[rows_ + c] = static_cast<int>(component_cols_.size());
      component_cols_.push_back(c);
    }
    row_first_.assign({0, static_cast<int>(component_rows_.size())});
    col_first_.assign({0, static_cast<int>(component_cols_.size())});
    pair_first_.assign({0, static_cast<int>(active_.size())});
    std::swap(by_component_, active_);
  }

  /// group_components() once parent_ points each node of an active pair (seen_) at the same
  /// node of its component. Components are labelled in the key order of their first row; each
  /// node's local index is its rank among its component's rows (by key) or columns (by index).
  void label_components() {
    const int n = rows_ + cols_;
    assign_with_room(root_label_, static_cast<std::size_t>(n), -1);
    row_first_.clear();
    col_first_.clear();
    pair_first_.clear();
    count_ = 0;
    for (const auto& key_row : row_order_) {
      const int x = key_row.second;
      if (!seen_[x]) continue;
      int& label = root_label_[parent_[x]];
      if (label < 0) {
        label = count_++;
        row_first_.push_back(0);
        col_first_.push_back(0);
        pair_first_.push_back(0);
      }
      local_[x] = row_first_[label]++;
    }
    for (int x = rows_; x < n; ++x) {
      if (seen_[x]) local_[x] = col_first_[root_label_[parent_[x]]]++;
    }
    resize_with_room(pair_label_, active_.size());
    for (std::size_t i = 0; i < active_.size(); ++i) {
      const int label = root_label_[parent_[pairs_[active_[i]].row]];
      pair_label_[i] = label;
      ++pair_first_[label];
    }
    exclusive_prefix_sum(row_first_);
    exclusive_prefix_sum(col_first_);
    exclusive_prefix_sum(pair_first_);
    resize_with_room(component_rows_, static_cast<std::size_t>(row_first_.back()));
    resize_with_room(component_cols_, static_cast<std::size_t>(col_first_.back()));
    for (int x = 0; x < n; ++x) {
      if (!seen_[x]) continue;
      const int label = root_label_[parent_[x]];
      if (x < rows_) {
        component_rows_[row_first_[label] + local_[x]] = x;
      } else {
        component_cols_[col_first_[label] + local_[x]] = x - rows_;
      }
    }
    resize_with_room(by_component_, active_.size());
    resize_with_room(fill_, static_cast<std::size_t>(count_));
    std::copy(pair_first_.begin(), pair_first_.end() - 1, fill_.begin());
    for (std::size_t i = 0; i < active_.size(); ++i)
      by_component_[fill_[pair_label_[i]]++] = active_[i];
  }

  /// Marks the nodes of the active pairs in seen_ and points each at the same node of its
  /// component in parent_, by union-find.
  void join_by_union_find() {
    const int n = rows_ + cols_;
    resize_with_room(parent_, static_cast<std::size_t>(n));
    assign_with_room(seen_, static_cast<std::size_t>(n), char{0});
    for (int x = 0; x < n; ++x) parent_[x] = x;
    for (const int t : active_) {
      const int row = pairs_[t].row;
      const int col = rows_ + pairs_[t].col;
      seen_[row] = 1;
      seen_[col] = 1;
      const int a = find(row);
      const int b = find(col);
      if (a != b) parent_[std::max(a, b)] = std::min(a, b);
    }
    // Each node's parent is smaller than the node, so one ascending pass points every node at
    // its root.
    for (int x = 0; x < n; ++x) parent_[x] = parent_[parent_[x]];
  }

  /// For at most 64 rows (a frame of one plant): each column's rows as a bit mask in col_rows_,
  /// merged into the disjoint row sets of the components in row_sets_. The union-find's chains
  /// of dependent loads and unpredictable loop exits cost more than these few word operations.
  void merge_masks() {
    assign_with_room(col_rows_, static_cast<std::size_t>(cols_), std::uint64_t{0});
    for (const int t : active_) {
      const Pair& p = pairs_[t];
      col_rows_[p.col] |= std::uint64_t{1} << p.row;
    }
    // Merging a column's rows with every set they meet keeps the sets disjoint, so a set that
    // missed the column's rows misses the merged set too: one pass over the sets suffices.
    row_sets_.clear();
    for (int c = 0; c < cols_; ++c) {
      std::uint64_t merged = col_rows_[c];
      if (merged == 0) continue;
      for (std::size_t k = 0; k < row_sets_.size();) {
        if ((row_sets_[k] & merged) != 0) {
          merged |= row_sets_[k];
          row_sets_[k] = row_sets_.back();
          row_sets_.pop_back();
        } else {
          ++k;
        }
      }
      row_sets_.push_back(merged);
    }
  }

  /// What join_by_union_find() gives, from the sets of merge_masks(): each node of a set, and
  /// each column with rows, points at the set's lowest row.
  void parents_from_masks() {
    const int n = rows_ + cols_;
    resize_with_room(parent_, static_cast<std::size_t>(n));
    assign_with_room(seen_, static_cast<std::size_t>(n), char{0});
    for (const std::uint64_t set : row_sets_) {
      const int first = lowest_bit(set);
      for (std::uint64_t rest = set; rest != 0; rest &= rest - 1) {
        parent_[lowest_bit(rest)] = first;
        seen_[lowest_bit(rest)] = 1;
      }
    }
    for (int c = 0; c < cols_; ++c) {
      if (col_rows_[c] == 0) continue;
      parent_[rows_ + c] = parent_[lowest_bit(col_rows_[c])];
      seen_[rows_ + c] = 1;
    }
  }

  /// The rows in key order, once per frame: both passes use it.
  void sort_rows() {
    row_order_.clear();
    for (int x = 0; x < rows_; ++x) row_order_.emplace_back(key_[x], x);
    if (rows_ > 64) {
      std::sort(row_order_.begin(), row_order_.end());
    } else {
      // The tracker adds the rows of a small world model in slot order, which is nearly id
      // order: each row out of place moves into it, and the test of the others is well
      // predicted where a general sort's are not.
      for (auto it = row_order_.begin(); it != row_order_.end(); ++it) {
        if (it != row_order_.begin() && *it < *(it - 1)) {
          std::rotate(std::upper_bound(row_order_.begin(), it, *it), it, it + 1);
        }
      }
    }
    rows_sorted_ = true;
  }

  /// Turns counts into offsets: v[k] = sum of the counts before k, and one more entry, the total.
  static void exclusive_prefix_sum(std::vector<int>& v) {
    int sum = 0;
    for (int& x : v) {
      const int count = x;
      x = sum;
      sum += count;
    }
    v.push_back(sum);
  }

  /// Solves component k: rows by key, then columns by index, then (with dummies) one zero-cost
  /// column per row in row order, every pair's cost lowered by `shift`.
  void solve_component(int k, Scalar shift, bool dummies) {
    const int nr = row_first_[k + 1] - row_first_[k];
    const int nd = col_first_[k + 1] - col_first_[k];
    const int nc = nd + (dummies ? nr : 0);
    if (nr == 1 || (nd == 1 && !dummies)) {
      solve_line(k, shift, nr == 1, dummies);
      return;
    }

    // The layout of solve_assignment's sub-problems: row-major, transposed when rows > cols.
    const bool transposed = nr > nc;
    const auto cell = [&](int a, int b) -> double& {
      return transposed ? sub_[static_cast<std::size_t>(b) * static_cast<std::size_t>(nr) + a]
                        : sub_[static_cast<std::size_t>(a) * static_cast<std::size_t>(nc) + b];
    };
    const std::size_t size = static_cast<std::size_t>(nr) * static_cast<std::size_t>(nc);
    if (sub_.size() < size) resize_with_room(sub_, size);
    std::fill(sub_.begin(), sub_.begin() + static_cast<std::ptrdiff_t>(size),
              std::numeric_limits<double>::infinity());
    for (int s = pair_first_[k]; s < pair_first_[k + 1]; ++s) {
      const Pair& p = pairs_[by_component_[s]];
      cell(local_[p.row], local_[rows_ + p.col]) = static_cast<double>(p.cost - shift);
    }
    if (dummies) {
      for (int a = 0; a < nr; ++a) cell(a, nd + a) = 0.0;
    }
    const int short_side = std::min(nr, nc);
    if (match_.size() < static_cast<std::size_t>(short_side)) {
      resize_with_room(match_, static_cast<std::size_t>(short_side));
    }
    if (!jv_.solve(sub_.data(), short_side, std::max(nr, nc), match_.data(), true)) {
      solve_parts(short_side, std::max(nr, nc));
    }
    for (int p = 0; p < short_side; ++p) {
      if (match_[p] >= 0) {
        record(k, transposed ? match_[p] : p, transposed ? p : match_[p], nd);
      }
    }
  }

  /// Solves component k when it has one row (`one_row`) or, without dummies, one column: what
  /// JvSolver does with a single row, here without building the matrix. The row takes the first
  /// cheapest entry along the other side (columns by index, or rows by key), the row's dummy
  /// last among its columns; with v = 0 at the start, as for every rectangular matrix, the
  /// solver's reduced costs are the costs themselves.
  void solve_line(int k, Scalar shift, bool one_row, bool dummies) {
    double best = std::numeric_limits<double>::infinity();
    int best_at = -1;  // local index along the long side
    const Pair* best_pair = nullptr;
    for (int s = pair_first_[k]; s < pair_first_[k + 1]; ++s) {
      const Pair& p = pairs_[by_component_[s]];
      const double c = static_cast<double>(p.cost - shift);
      const int at = one_row ? local_[rows_ + p.col] : local_[p.row];
      if (c < best || (c == best && at < best_at)) {
        best = c;
        best_at = at;
        best_pair = &p;
      }
    }
    if (dummies && 0.0 < best) return;  // the row's zero-cost dummy column is cheaper
    row_match_[best_pair->row] = best_pair->col;
    col_match_[best_pair->col] = best_pair->row;
  }

  /// For a sub-problem (the nr x nc matrix in sub_, nr <= nc) that JvSolver could not assign
  /// completely, replaces its maximum matching in match_ by the minimum-cost one among the
  /// maximum-cardinality matchings, as solve_assignment does: the split of matching_parts.hpp
  /// into parts that can each be assigned completely, each part solved on its own in the same
  /// layout. The split is the coarse Dulmage–Mendelsohn decomposition, which does not depend on
  /// the maximum matching it starts from; it is redone here on storage that persists.
  void solve_parts(int nr, int nc) {
    split_parts(nr, nc);
    std::fill(match_.begin(), match_.begin() + nr, -1);
    for (const MatchingPart part : {surplus_rows, surplus_cols, perfect}) {
      part_rows_.clear();
      part_cols_.clear();
      for (int p = 0; p < nr; ++p) {
        if (row_part_[p] == part) part_rows_.push_back(p);
      }
      for (int q = 0; q < nc; ++q) {
        if (col_part_[q] == part) part_cols_.push_back(q);
      }
      if (part_rows_.empty() || part_cols_.empty()) continue;
      const int a_count = static_cast<int>(part_rows_.size());
      const int b_count = static_cast<int>(part_cols_.size());
      const bool transposed = a_count > b_count;
      if (part_.size() < part_rows_.size() * part_cols_.size()) {
        resize_with_room(part_, part_rows_.size() * part_cols_.size());
      }
      for (int a = 0; a < a_count; ++a) {
        for (int b = 0; b < b_count; ++b) {
          const double c =
              sub_[static_cast<std::size_t>(part_rows_[a]) * static_cast<std::size_t>(nc) +
                   static_cast<std::size_t>(part_cols_[b])];
          if (transposed) {
            part_[static_cast<std::size_t>(b) * static_cast<std::size_t>(a_count) + a] = c;
          } else {
            part_[static_cast<std::size_t>(a) * static_cast<std::size_t>(b_count) + b] = c;
          }
        }
      }
      const int pr = std::min(a_count, b_count);
      if (part_match_.size() < static_cast<std::size_t>(pr)) {
        resize_with_room(part_match_, static_cast<std::size_t>(pr));
      }
      // Complete by construction.
      jv_.solve(part_.data(), pr, std::max(a_count, b_count), part_match_.data(), true);
      for (int x = 0; x < pr; ++x) {
        const int y = part_match_[x];
        if (y < 0) continue;
        match_[transposed ? part_rows_[y] : part_rows_[x]] =
            transposed ? part_cols_[x] : part_cols_[y];
      }
    }
  }

  /// Labels the rows and columns of the nr x nc matrix in sub_ by part, given the maximum
  /// matching in match_: alternating breadth-first searches from the free rows and the free
  /// columns (A. L. Dulmage and N. S. Mendelsohn, Canad. J. Math. 10, 1958).
  void split_parts(int nr, int nc) {
    const auto allowed = [&](int i, int j) {
      return sub_[static_cast<std::size_t>(i) * static_cast<std::size_t>(nc) + j] <
             std::numeric_limits<double>::infinity();
    };
    assign_with_room(row_of_col_, static_cast<std::size_t>(nc), -1);
    for (int i = 0; i < nr; ++i) {
      if (match_[i] >= 0) row_of_col_[match_[i]] = i;
    }
    assign_with_room(row_part_, static_cast<std::size_t>(nr), perfect);
    assign_with_room(col_part_, static_cast<std::size_t>(nc), perfect);
    queue_.clear();
    for (int i = 0; i < nr; ++i) {
      if (match_[i] < 0) {
        row_part_[i] = surplus_rows;
        queue_.push_back(i);
      }
    }
    for (std::size_t h = 0; h < queue_.size(); ++h) {
      const int i = queue_[h];
      for (int j = 0; j < nc; ++j) {
        if (!allowed(i, j) || col_part_[j] != perfect) continue;
        col_part_[j] = surplus_rows;
        const int r = row_of_col_[j];
        if (r >= 0 && row_part_[r] == perfect) {
          row_part_[r] = surplus_rows;
          queue_.push_back(r);
        }
      }
    }
    queue_.clear();
    for (int j = 0; j < nc; ++j) {
      if (row_of_col_[j] < 0) {
        col_part_[j] = surplus_cols;
        queue_.push_back(j);
      }
    }
    for (std::size_t h = 0; h < queue_.size(); ++h) {
      const int j = queue_[h];
      for (int i = 0; i < nr; ++i) {
        if (!allowed(i, j) || row_part_[i] != perfect) continue;
        row_part_[i] = surplus_cols;
        const int k = match_[i];
        if (k >= 0 && col_part_[k] == perfect) {
          col_part_[k] = surplus_cols;
          queue_.push_back(k);
        }
      }
    }
  }

  /// Matches local row a of component k with its local column b unless b is a dummy (b >= nd).
  void record(int k, int a, int b, int nd) {
    if (b >= nd) return;
    const int row = component_rows_[row_first_[k] + a];
    const int col = component_cols_[col_first_[k] + b];
    row_match_[row] = col;
    col_match_[col] = row;
  }

  int rows_ = 0, cols_ = 0;
  std::vector<Pair> pairs_;
  std::vector<std::uint64_t> key_;
  std::vector<int> row_match_, col_match_;

  std::vector<std::pair<std::uint64_t, int>> row_order_;  ///< (key, row), sorted once a frame
  bool rows_sorted_ = false;

  // Per-pass scratch.
  std::vector<int> active_, parent_, root_label_, pair_label_, by_component_;
  std::vector<char> seen_;  ///< per node: whether an active pair has it
  std::vector<std::uint64_t> col_rows_, row_sets_;
  std::vector<int> row_first_, col_first_, pair_first_, fill_;
  std::vector<int> component_rows_, component_cols_, local_;
  int count_ = 0;
  std::vector<double> sub_;
  std::vector<int> match_;
  JvSolver jv_;
  std::vector<int> row_of_col_, queue_, part_rows_, part_cols_, part_match_;
  std::vector<MatchingPart> row_part_, col_part_;
  std::vector<double> part_;
};

}  // namespace detail
}  // namespace agrimot
