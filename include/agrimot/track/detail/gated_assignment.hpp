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
    assign_with_room(col_match_, static_cast<std::size_t>(cols), -1);
  }

  /// Adds a track, `key` giving its place in id order; returns its row.
  int add_row(std::uint64_t key) {
    key_.push_back(key);
    row_match_.push_back(-1);
    return rows_++;
  }
  /// A gated pair; each (row, col) at most once.
  void add(int row, int col, Scalar cost) { pairs_.push_back({row, col, cost}); }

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

  /// Components of the active pairs over the nodes rows (0 .. rows-1) and columns (rows ..), with
  /// each component's nodes and pairs in flat arrays (counting sort by component).
  void group_components() {
    const int n = rows_ + cols_;
    resize_with_room(parent_, static_cast<std::size_t>(n));
    for (int x = 0; x < n; ++x) parent_[x] = x;
    for (const int t : active_) {
      const int a = find(pairs_[t].row);
      const int b = find(rows_ + pairs_[t].col);
      if (a != b) parent_[std::max(a, b)] = std::min(a, b);
    }
    // Each node's parent is smaller than the node, so one ascending pass points every node at
    // its root.
    for (int x = 0; x < n; ++x) parent_[x] = parent_[parent_[x]];
    // Label each root in order of first appearance; count each component's pairs and nodes.
    assign_with_room(root_label_, static_cast<std::size_t>(n), -1);
    assign_with_room(seen_, static_cast<std::size_t>(n), char{0});
    resize_with_room(pair_label_, active_.size());
    node_first_.clear();
    pair_first_.clear();
    members_.clear();
    count_ = 0;
    const auto add_member = [&](int x, int label) {
      if (seen_[x]) return;
      seen_[x] = 1;
      members_.push_back({x, label});
      ++node_first_[label];
    };
    for (std::size_t i = 0; i < active_.size(); ++i) {
      const Pair& p = pairs_[active_[i]];
      int& label = root_label_[parent_[p.row]];
      if (label < 0) {
        label = count_++;
        node_first_.push_back(0);
        pair_first_.push_back(0);
      }
      pair_label_[i] = label;
      ++pair_first_[label];
      add_member(p.row, label);
      add_member(rows_ + p.col, label);
    }
    exclusive_prefix_sum(node_first_);
    exclusive_prefix_sum(pair_first_);
    resize_with_room(nodes_, members_.size());
    resize_with_room(fill_, node_first_.size() - 1);
    std::copy(node_first_.begin(), node_first_.end() - 1, fill_.begin());
    for (const auto& [x, label] : members_) nodes_[fill_[label]++] = x;
    resize_with_room(by_component_, active_.size());
    std::copy(pair_first_.begin(), pair_first_.end() - 1, fill_.begin());
    for (std::size_t i = 0; i < active_.size(); ++i)
      by_component_[fill_[pair_label_[i]]++] = active_[i];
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
    sorted_rows_.clear();
    sorted_cols_.clear();
    for (int s = node_first_[k]; s < node_first_[k + 1]; ++s) {
      const int x = nodes_[s];
      if (x < rows_) {
        sorted_rows_.push_back({key_[x], x});
      } else {
        sorted_cols_.push_back(x - rows_);
      }
    }
    std::sort(sorted_rows_.begin(), sorted_rows_.end());
    std::sort(sorted_cols_.begin(), sorted_cols_.end());
    const int nr = static_cast<int>(sorted_rows_.size());
    const int nd = static_cast<int>(sorted_cols_.size());
    const int nc = nd + (dummies ? nr : 0);
    resize_with_room(local_, static_cast<std::size_t>(rows_ + cols_));
    for (int a = 0; a < nr; ++a) local_[sorted_rows_[a].second] = a;
    for (int b = 0; b < nd; ++b) local_[rows_ + sorted_cols_[b]] = b;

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
    if (jv_.solve(sub_.data(), short_side, std::max(nr, nc), match_.data())) {
      for (int p = 0; p < short_side; ++p) {
        if (match_[p] >= 0) {
          record(transposed ? match_[p] : p, transposed ? p : match_[p], nd);
        }
      }
      return;
    }
    solve_parts(short_side, std::max(nr, nc));
    for (int p = 0; p < short_side; ++p) {
      if (match_[p] >= 0) record(transposed ? match_[p] : p, transposed ? p : match_[p], nd);
    }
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
      jv_.solve(part_.data(), pr, std::max(a_count, b_count), part_match_.data());  // complete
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

  /// Matches local row a with local column b unless b is a dummy (b >= nd).
  void record(int a, int b, int nd) {
    if (b >= nd) return;
    const int row = sorted_rows_[a].second;
    const int col = sorted_cols_[b];
    row_match_[row] = col;
    col_match_[col] = row;
  }

  int rows_ = 0, cols_ = 0;
  std::vector<Pair> pairs_;
  std::vector<std::uint64_t> key_;
  std::vector<int> row_match_, col_match_;

  // Per-pass scratch.
  std::vector<int> active_, parent_, root_label_, pair_label_, nodes_, by_component_;
  std::vector<char> seen_;
  std::vector<std::pair<int, int>> members_;  ///< node and its component
  std::vector<int> node_first_, pair_first_, fill_;
  int count_ = 0;
  std::vector<std::pair<std::uint64_t, int>> sorted_rows_;
  std::vector<int> sorted_cols_, local_;
  std::vector<double> sub_;
  std::vector<int> match_;
  JvSolver jv_;
  std::vector<int> row_of_col_, queue_, part_rows_, part_cols_, part_match_;
  std::vector<MatchingPart> row_part_, col_part_;
  std::vector<double> part_;
};

}  // namespace detail
}  // namespace agrimot
