#pragma once
/// \file
/// The shortest-augmenting-path core (Jonker–Volgenant family) for one dense cost matrix.

#include <algorithm>
#include <cstddef>
#include <limits>
#include <vector>

namespace agrimot {
namespace detail {

/// Minimum-cost assignment of every row of one dense matrix with rows <= cols, +inf marking
/// forbidden pairs: LAPJV initialisation (column reduction and reduction transfer when square,
/// then augmenting row reduction), then one Dijkstra search per row still free.
///
/// Duals u (rows) and v (columns) keep every reduced cost c(i,j) - u(i) - v(j) >= 0 and assigned
/// pairs at 0; in a rectangular matrix the free columns share the largest v. These are the
/// optimality conditions, so an assignment of every row is of minimum cost. A row whose search
/// reaches no free column is skipped: the result is then a maximum-cardinality assignment (an
/// unreachable row stays unreachable after later augmentations), not necessarily of minimum cost.
///
/// After R. Jonker and A. Volgenant, "A shortest augmenting path algorithm for dense and sparse
/// linear assignment problems", Computing 38 (1987), and D. F. Crouse, "On implementing 2D
/// rectangular assignment algorithms", IEEE Trans. Aerospace and Electronic Systems 52 (2016).
///
/// Costs and duals are doubles whatever the caller's Scalar: the duals accumulate differences of
/// costs over many augmentations, and float would lose near-ties and with them the optimum.
/// Buffers persist between calls, so a reused solver allocates only when it grows.
class JvSolver {
 public:
  /// Solves the rows x cols row-major matrix at `cost` (rows <= cols; entries finite or +inf, of
  /// magnitude far below overflow) and writes each row's column, or -1, to `row_to_col`. Returns
  /// whether every row was assigned, i.e. whether the answer is the minimum-cost one. `gated`
  /// tells that many entries are +inf, a matter of speed only: the answer is the same.
  bool solve(const double* cost, int rows, int cols, int* row_to_col, bool gated = false) {
    c_ = cost;
    nr_ = rows;
    nc_ = cols;
    reserve();
    std::fill(row_to_col_, row_to_col_ + nr_, -1);
    std::fill(col_to_row_, col_to_row_ + nc_, -1);
    nfree_ = 0;
    if (nr_ != nc_ || !reduce_columns()) {
      // Free columns must share the largest v: start all at 0 and only ever lower v.
      std::fill(v_, v_ + nc_, 0.0);
      for (int i = 0; i < nr_; ++i) free_rows_[nfree_++] = i;
    } else {
      transfer_reductions();
    }
    for (int round = 0; round < 2 && nfree_ > 0; ++round) {
      if (gated) {
        reduce_augmenting_rows<true>();
      } else {
        reduce_augmenting_rows<false>();
      }
    }
    for (int i = 0; i < nr_; ++i) {
      if (row_to_col_[i] >= 0) u_[i] = row_ptr(i)[row_to_col_[i]] - v_[row_to_col_[i]];
    }
    bool complete = true;
    for (int k = 0; k < nfree_; ++k) complete = augment_from(free_rows_[k]) && complete;
    std::copy(row_to_col_, row_to_col_ + nr_, row_to_col);
    return complete;
  }

  /// What solve() gives for a matrix of one row, without its setup of the duals, which costs more
  /// than the scan: the row's first cheapest allowed column. With v = 0 the row reduction takes
  /// the first column of least reduced cost, which is the cost itself, and nothing evicts it (a
  /// 1 x 1 matrix, reduced by columns, ends the same). Components of one track, the common case
  /// of a gated frame, pose such problems. A separate entry point, so that solve() itself is
  /// compiled as before (with the test inside it, the dense solves took 3 % more instructions).
  static bool solve_one_row(const double* cost, int cols, int* row_to_col) {
    double least = inf;
    int best = -1;
    for (int j = 0; j < cols; ++j) {
      if (cost[j] < least) {
        least = cost[j];
        best = j;
      }
    }
    row_to_col[0] = best;
    return best >= 0;
  }

 private:
  static constexpr double inf = std::numeric_limits<double>::infinity();

  /// The unscanned column nearest to the search tree, preferring a free one among equals.
  struct Nearest {
    double dist;
    int col;
  };

  const double* row_ptr(int i) const {
    return c_ + static_cast<std::size_t>(i) * static_cast<std::size_t>(nc_);
  }

  /// Points the per-row and per-column arrays into two buffers grown only when needed.
  void reserve() {
    const std::size_t r = static_cast<std::size_t>(nr_);
    const std::size_t c = static_cast<std::size_t>(nc_);
    if (reals_.size() < r + 4 * c) reals_.resize(r + 4 * c);
    if (ints_.size() < 3 * r + 3 * c) ints_.resize(3 * r + 3 * c);
    u_ = reals_.data();
    v_ = u_ + r;
    d_ = v_ + c;
    scanned_d_ = d_ + c;
    scanned_v_ = scanned_d_ + c;
    row_to_col_ = ints_.data();
    free_rows_ = row_to_col_ + r;
    matches_ = free_rows_ + r;
    col_to_row_ = matches_ + r;
    pred_ = col_to_row_ + c;
    scanned_ = pred_ + c;
  }

  /// v(j) = min over rows of c(i,j); each row takes the first column it is the minimum of.
  /// False, changing nothing assigned, when a column has no allowed entry.
  bool reduce_columns() {
    double* colmin = d_;
    int* argmin = pred_;
    std::fill(colmin, colmin + nc_, inf);
    for (int i = 0; i < nr_; ++i) {
      const double* row = row_ptr(i);
      for (int j = 0; j < nc_; ++j) {
        if (row[j] < colmin[j]) {
          colmin[j] = row[j];
          argmin[j] = i;
        }
      }
    }
    if (std::find(colmin, colmin + nc_, inf) != colmin + nc_) return false;
    std::fill(matches_, matches_ + nr_, 0);
    for (int j = nc_ - 1; j >= 0; --j) {
      v_[j] = colmin[j];
      const int i = argmin[j];
      if (matches_[i]++ == 0) {
        row_to_col_[i] = j;
        col_to_row_[j] = i;
      }
    }
    return true;
  }

  /// A row that is the minimum of exactly one column lowers that column's v by the row's second
  /// smallest reduced cost, which keeps the pair tight and makes the column dearer to others.
  void transfer_reductions() {
    for (int i = 0; i < nr_; ++i) {
      if (matches_[i] == 0) {
        free_rows_[nfree_++] = i;
      } else if (matches_[i] == 1) {
        const int j1 = row_to_col_[i];
        const double* row = row_ptr(i);
        double second = inf;
        for (int j = 0; j < j1; ++j) second = std::min(second, row[j] - v_[j]);
        for (int j = j1 + 1; j < nc_; ++j) second = std::min(second, row[j] - v_[j]);
        if (second < inf) v_[j1] -= second;
      }
    }
  }

  /// One round of augmenting row reduction over the free rows: each takes its cheapest column
  /// (lowering that column's v to the row's second cheapest) and evicts the column's holder.
  /// Work is capped at about two row scans per row (the best trade against the searches on random
  /// matrices of 64 to 2048 rows), so that near-ties cannot make the round crawl; rows left over
  /// go to the searches. `selects`: find a row's two cheapest columns by selects instead of
  /// branches, faster on gated matrices, where whether an entry is among them is as good as
  /// random; on dense ones the branches are soon predicted and the selects cost more.
  template <bool selects>
  void reduce_augmenting_rows() {
    const int listed = nfree_;
    long budget = 2L * nr_ + 16;
    int k = 0;
    nfree_ = 0;
    while (k < listed && budget-- > 0) {
      const int i = free_rows_[k++];
      const double* row = row_ptr(i);
      double u1 = inf;
      double u2 = inf;
      int j1 = -1;
      int j2 = -1;
      for (int j = 0; j < nc_; ++j) {
        const double h = row[j] - v_[j];
        if constexpr (selects) {
          // One select each, which compile to conditional moves: a nested choice became a branch.
          const bool first = h < u1;
          const bool second = h < u2;
          const int j2_unless_first = second ? j : j2;
          j2 = first ? j1 : j2_unless_first;
          j1 = first ? j : j1;
          u2 = std::min(u2, std::max(u1, h));  // u1 if h < u1, else min(u2, h): u1 <= u2
          u1 = std::min(u1, h);
        } else if (h < u2) {
          if (h < u1) {
            u2 = u1;
            j2 = j1;
            u1 = h;
            j1 = j;
          } else {
            u2 = h;
            j2 = j;
          }
        }
      }
      if (j1 < 0) {  // no allowed column: its search will fail
        free_rows_[nfree_++] = i;
        continue;
      }
      int i0 = col_to_row_[j1];
      bool again_now = false;
      if (u1 < u2) {
        if (u2 < inf) {
          v_[j1] -= u2 - u1;
          again_now = true;
        }
      } else if (i0 >= 0) {
        j1 = j2;
        i0 = col_to_row_[j2];
      }
      if (i0 >= 0) {
        row_to_col_[i0] = -1;
        if (again_now) {
          free_rows_[--k] = i0;
        } else {
          free_rows_[nfree_++] = i0;
        }
      }
      row_to_col_[i] = j1;
      col_to_row_[j1] = i;
    }
    while (k < listed) free_rows_[nfree_++] = free_rows_[k++];
  }

  /// Dijkstra from free row f over the reduced costs, then augmentation along the shortest path
  /// to a free column; false, changing nothing, when no free column is reachable.
  bool augment_from(int f) {
    u_[f] = 0.0;
    std::fill(d_, d_ + nc_, inf);
    ns_ = 0;
    const int sink = grow_tree(relax(f, 0.0));
    if (sink < 0) return false;
    update_duals();
    u_[f] += min_val_;
    augment(sink);
    return true;
  }

  /// Relaxes every unscanned column from row i, whose distance minus u(i) is h, and returns the
  /// nearest unscanned column. Scanned columns carry v = -inf and d = +inf, so one contiguous loop
  /// skips them without a branch on a flag.
  Nearest relax(int i, double h) {
    const double* row = row_ptr(i);
    Nearest best{inf, -1};
    for (int j = 0; j < nc_; ++j) {
      const double r = h + row[j] - v_[j];
      if (r < d_[j]) {
        d_[j] = r;
        pred_[j] = i;
      }
      if (d_[j] < best.dist || (d_[j] == best.dist && col_to_row_[j] < 0)) {
        best.dist = d_[j];
        best.col = j;
      }
    }
    return best;
  }

  /// Finalises the nearest column until it is a free one (returned, with its distance in
  /// min_val_) or none is reachable (-1, with v restored).
  int grow_tree(Nearest nearest) {
    while (nearest.dist < inf) {
      const int j = nearest.col;
      const int slot = ns_++;
      scanned_[slot] = j;
      scanned_d_[slot] = nearest.dist;
      scanned_v_[slot] = v_[j];
      v_[j] = -inf;
      d_[j] = inf;
      const int i = col_to_row_[j];
      if (i < 0) {
        min_val_ = nearest.dist;
        return j;
      }
      nearest = relax(i, nearest.dist - u_[i]);
    }
    for (int k = 0; k < ns_; ++k) v_[scanned_[k]] = scanned_v_[k];
    return -1;
  }

  /// Shifts the duals of the scanned rows and columns so the new tree's edges are tight.
  void update_duals() {
    for (int k = 0; k < ns_; ++k) {
      const int j = scanned_[k];
      const double delta = min_val_ - scanned_d_[k];
      v_[j] = scanned_v_[k] - delta;
      if (col_to_row_[j] >= 0) u_[col_to_row_[j]] += delta;
    }
  }

  /// Flips the alternating path that ends at free column `sink`.
  void augment(int sink) {
    for (int j = sink;;) {
      const int i = pred_[j];
      col_to_row_[j] = i;
      const int previous = row_to_col_[i];
      row_to_col_[i] = j;
      if (previous < 0) return;
      j = previous;
    }
  }

  const double* c_ = nullptr;
  int nr_ = 0;
  int nc_ = 0;
  int nfree_ = 0;
  int ns_ = 0;
  double min_val_ = 0.0;
  std::vector<double> reals_;
  std::vector<int> ints_;
  double* u_ = nullptr;          ///< row duals
  double* v_ = nullptr;          ///< column duals (-inf while scanned)
  double* d_ = nullptr;          ///< tentative distances (+inf once scanned)
  double* scanned_d_ = nullptr;  ///< final distance of each scanned column, in scan order
  double* scanned_v_ = nullptr;  ///< v of each scanned column before the search
  int* row_to_col_ = nullptr;    ///< column of each row, -1 = free
  int* free_rows_ = nullptr;
  int* matches_ = nullptr;     ///< per row, how many columns it is the minimum of
  int* col_to_row_ = nullptr;  ///< row of each column, -1 = free
  int* pred_ = nullptr;        ///< row that last lowered each column's distance
  int* scanned_ = nullptr;
};

}  // namespace detail
}  // namespace agrimot
