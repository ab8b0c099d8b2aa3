#pragma once
/// \file
/// Solves independent sub-problems of one assignment and gathers their answers.

#include <algorithm>
#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

#include "agrimot/assign/assignment.hpp"
#include "agrimot/assign/detail/components.hpp"
#include "agrimot/assign/detail/jv_solver.hpp"
#include "agrimot/assign/detail/matching_parts.hpp"
#include "agrimot/core/detail/int_index.hpp"
#include "agrimot/core/detail/vector_headroom.hpp"

namespace agrimot {
namespace detail {

/// Write access to a sub-problem's dense matrix by (row, col) position within the sub-problem,
/// whatever its layout (the solver stores it transposed when it has more rows than columns).
class SubMatrix {
 public:
  /// The rows x cols matrix at `data`, stored row-major, or column-major when `transposed`.
  SubMatrix(double* data, int rows, int cols, bool transposed)
      : data_(data),
        rows_(static_cast<std::size_t>(rows)),
        cols_(static_cast<std::size_t>(cols)),
        transposed_(transposed) {}

  /// Entry (a, b).
  double& operator()(int a, int b) const {
    const auto ua = static_cast<std::size_t>(a);
    const auto ub = static_cast<std::size_t>(b);
    return transposed_ ? data_[ub * rows_ + ua] : data_[ua * cols_ + ub];
  }

 private:
  double* data_;
  std::size_t rows_, cols_;
  bool transposed_;
};

/// Runs JvSolver on the dense matrix of each sub-problem (a component, or the whole problem) and
/// writes its pairs into one rows x cols Assignment; shared by the dense and sparse entry points.
/// A sub-problem that cannot be assigned completely is split along the maximum matching JvSolver
/// found into parts that can (MatchingSplit), and each part is solved exactly. Storage persists,
/// so a reused solver allocates only when a problem outgrows earlier ones.
class SubproblemSolver {
 public:
  /// Starts a rows x cols problem with nothing assigned.
  void reset(int rows, int cols) {
    assign_with_headroom(out_.row_to_col, static_cast<std::size_t>(rows), -1);
    assign_with_headroom(out_.col_to_row, static_cast<std::size_t>(cols), -1);
    out_.total_cost = 0.0;
    resize_with_headroom(cost_of_row_, static_cast<std::size_t>(rows));
    resize_with_headroom(assigned_, static_cast<std::size_t>(std::min(rows, cols)));
    assigned_count_ = 0;
  }

  /// Solves the sub-problem on `rows` x `cols`, whose matrix starts all +inf (forbidden);
  /// fill(sub) must set sub(a, b) to cost(rows[a], cols[b]) for the allowed pairs. With
  /// `own_columns`, the sub-problem has one more column per row after `cols`, row a's at
  /// b = cols.size() + a, allowed for that row only and at cost 0 (set here): a row matched to
  /// its own column stays unassigned.
  template <class Fill>
  void solve(IndexSpan rows, IndexSpan cols, bool own_columns, Fill&& fill) {
    const int nc = cols.size() + (own_columns ? rows.size() : 0);
    const std::size_t n = static_cast<std::size_t>(rows.size()) * static_cast<std::size_t>(nc);
    if (sub_.size() < n) resize_with_headroom(sub_, n);
    std::fill(sub_.begin(), sub_.begin() + static_cast<std::ptrdiff_t>(n), inf);
    const bool transposed = rows.size() > nc;
    const SubMatrix sub(sub_.data(), rows.size(), nc, transposed);
    fill(sub);
    if (own_columns) {
      for (int a = 0; a < rows.size(); ++a) sub(a, cols.size() + a) = 0.0;
    }
    solve_oriented(sub_.data(), rows, cols, transposed, true, own_columns);
  }

  /// Solves a sub-problem whose matrix `m` is already laid out as solve() lays it out: row-major
  /// rows x cols (with `own_columns`, rows x (cols + rows)), or cols x rows when `transposed`.
  /// `gated`: many entries are +inf (as in the components solve() is given), a hint to JvSolver.
  void solve_oriented(const double* m, IndexSpan rows, IndexSpan cols, bool transposed, bool gated,
                      bool own_columns = false) {
    const int nr = transposed ? cols.size() : rows.size();
    const int nc = transposed ? rows.size() : cols.size() + (own_columns ? rows.size() : 0);
    if (match_.size() < static_cast<std::size_t>(nr)) {
      resize_with_headroom(match_, static_cast<std::size_t>(nr));
    }
    const bool complete = nr == 1 ? JvSolver::solve_one_row(m, nc, match_.data())
                                  : jv_.solve(m, nr, nc, match_.data(), gated);
    if (!complete) solve_parts(m, nr, nc);
    for (int p = 0; p < nr; ++p) {
      const int q = at(match_, p);
      if (q < 0 || (!transposed && q >= cols.size())) continue;  // unassigned, or its own column
      const int row = transposed ? rows[q] : rows[p];
      const int col = transposed ? cols[p] : cols[q];
      at(out_.row_to_col, row) = col;
      at(out_.col_to_row, col) = row;
      std::pair<int, int>& pair = assigned_[assigned_count_++];
      pair.first = row;
      pair.second = col;
      at(cost_of_row_, row) = m[static_cast<std::size_t>(p) * static_cast<std::size_t>(nc) +
                                static_cast<std::size_t>(q)];
    }
  }

  /// The pairs gathered so far (total_cost is set by finish()).
  const Assignment& assignment() const { return out_; }
  /// Number of pairs gathered so far.
  int assigned_count() const { return static_cast<int>(assigned_count_); }
  /// The k-th pair gathered, (row, col), in the order the sub-problems were solved.
  const std::pair<int, int>& assigned(int k) const { return at(assigned_, k); }

  /// The gathered answer, swapped to the caller's frame when the sub-problems were posed on the
  /// transposed matrix; total_cost is summed in the caller's row order either way. Leaves the
  /// solver to be reset.
  Assignment finish(bool transposed) {
    if (transposed) std::swap(out_.row_to_col, out_.col_to_row);
    double total = 0.0;
    for (std::size_t i = 0; i < out_.row_to_col.size(); ++i) {
      const int j = out_.row_to_col[i];
      if (j >= 0) total += cost_of_row_[transposed ? static_cast<std::size_t>(j) : i];
    }
    out_.total_cost = total;
    return std::move(out_);
  }

 private:
  static constexpr double inf = std::numeric_limits<double>::infinity();

  /// Replaces the maximum matching in match_ by a minimum-cost one: each part of the nr x nc
  /// matrix m is assigned completely, and exactly, on its own.
  void solve_parts(const double* m, int nr, int nc) {
    split_.split(m, nr, nc, match_.data());
    std::fill(match_.begin(), match_.begin() + nr, -1);
    for (const MatchingPart part : {surplus_rows, surplus_cols, perfect}) {
      part_rows_.clear();
      part_cols_.clear();
      for (int p = 0; p < nr; ++p) {
        if (split_.row_part(p) == part) part_rows_.push_back(p);
      }
      for (int q = 0; q < nc; ++q) {
        if (split_.col_part(q) == part) part_cols_.push_back(q);
      }
      if (part_rows_.empty() || part_cols_.empty()) continue;
      const int a_count = static_cast<int>(part_rows_.size());
      const int b_count = static_cast<int>(part_cols_.size());
      const bool transposed = a_count > b_count;
      const std::size_t n = part_rows_.size() * part_cols_.size();
      if (part_.size() < n) resize_with_headroom(part_, n);
      const SubMatrix sub(part_.data(), a_count, b_count, transposed);
      for (int a = 0; a < a_count; ++a) {
        const double* row =
            m + static_cast<std::size_t>(at(part_rows_, a)) * static_cast<std::size_t>(nc);
        for (int b = 0; b < b_count; ++b) sub(a, b) = row[at(part_cols_, b)];
      }
      const int pr = std::min(a_count, b_count);
      const int pc = std::max(a_count, b_count);
      if (part_match_.size() < static_cast<std::size_t>(pr)) {
        resize_with_headroom(part_match_, static_cast<std::size_t>(pr));
      }
      jv_.solve(part_.data(), pr, pc, part_match_.data(), true);  // complete by construction
      for (int x = 0; x < pr; ++x) {
        const int y = at(part_match_, x);
        if (y < 0) continue;
        const int p = transposed ? at(part_rows_, y) : at(part_rows_, x);
        const int q = transposed ? at(part_cols_, x) : at(part_cols_, y);
        at(match_, p) = q;
      }
    }
  }

  JvSolver jv_;
  MatchingSplit split_;
  Assignment out_;
  std::vector<double> cost_of_row_;  ///< per assigned row
  std::vector<std::pair<int, int>> assigned_;
  std::size_t assigned_count_ = 0;
  std::vector<double> sub_, part_;
  std::vector<int> match_, part_match_, part_rows_, part_cols_;
};

}  // namespace detail
}  // namespace agrimot
