#pragma once
/// \file
/// Solves independent sub-problems of one assignment and gathers their answers.

#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>

#include "agrimot/assign/assignment.hpp"
#include "agrimot/assign/detail/components.hpp"
#include "agrimot/assign/detail/jv_solver.hpp"
#include "agrimot/assign/detail/matching_parts.hpp"

namespace agrimot {
namespace detail {

/// Write access to a sub-problem's dense matrix by (row, col) position within the sub-problem,
/// whatever its layout (the solver stores it transposed when it has more rows than columns).
class SubMatrix {
 public:
  SubMatrix(double* data, int rows, int cols, bool transposed)
      : data_(data),
        rows_(static_cast<std::size_t>(rows)),
        cols_(static_cast<std::size_t>(cols)),
        transposed_(transposed) {}

  double& operator()(int a, int b) const {
    const auto ua = static_cast<std::size_t>(a);
    const auto ub = static_cast<std::size_t>(b);
    return transposed_ ? data_[ub * rows_ + ua] : data_[ua * cols_ + ub];
  }
  /// Sets every entry to x.
  void fill(double x) const { std::fill(data_, data_ + rows_ * cols_, x); }

 private:
  double* data_;
  std::size_t rows_, cols_;
  bool transposed_;
};

/// Runs JvSolver on the dense matrix of each sub-problem (a component, or the whole problem) and
/// writes its pairs into one rows x cols Assignment; shared by the dense and sparse entry points.
/// A sub-problem that cannot be assigned completely is split along the maximum matching JvSolver
/// found into parts that can (split_by_maximum_matching), and each part is solved exactly.
class SubproblemSolver {
 public:
  SubproblemSolver(int rows, int cols) : cost_of_row_(static_cast<std::size_t>(rows), 0.0) {
    out_.row_to_col.assign(static_cast<std::size_t>(rows), -1);
    out_.col_to_row.assign(static_cast<std::size_t>(cols), -1);
  }

  /// Solves the sub-problem on `rows` x `cols`; fill(sub) must set sub(a, b) to
  /// cost(rows[a], cols[b]), +inf for forbidden pairs.
  template <class Fill>
  void solve(IndexSpan rows, IndexSpan cols, Fill&& fill) {
    const std::size_t n =
        static_cast<std::size_t>(rows.size()) * static_cast<std::size_t>(cols.size());
    if (sub_.size() < n) sub_.resize(n);
    const bool transposed = rows.size() > cols.size();
    fill(SubMatrix(sub_.data(), rows.size(), cols.size(), transposed));
    solve_oriented(sub_.data(), rows, cols, transposed, true);
  }

  /// Solves a sub-problem whose matrix `m` is already laid out as solve() lays it out: row-major
  /// rows x cols, or cols x rows when `transposed`. `gated`: many entries are +inf (as in the
  /// components solve() is given), a hint to JvSolver.
  void solve_oriented(const double* m, IndexSpan rows, IndexSpan cols, bool transposed,
                      bool gated) {
    const int nr = transposed ? cols.size() : rows.size();
    const int nc = transposed ? rows.size() : cols.size();
    if (match_.size() < static_cast<std::size_t>(nr)) match_.resize(static_cast<std::size_t>(nr));
    if (!jv_.solve(m, nr, nc, match_.data(), gated)) solve_parts(m, nr, nc);
    for (int p = 0; p < nr; ++p) {
      const int q = match_[p];
      if (q < 0) continue;
      const int row = transposed ? rows[q] : rows[p];
      const int col = transposed ? cols[p] : cols[q];
      out_.row_to_col[row] = col;
      out_.col_to_row[col] = row;
      cost_of_row_[row] = m[static_cast<std::size_t>(p) * static_cast<std::size_t>(nc) +
                            static_cast<std::size_t>(q)];
    }
  }

  /// The gathered answer, swapped to the caller's frame when the sub-problems were posed on the
  /// transposed matrix; total_cost is summed in the caller's row order either way.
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
  /// Replaces the maximum matching in match_ by a minimum-cost one: each part of the nr x nc
  /// matrix m is assigned completely, and exactly, on its own.
  void solve_parts(const double* m, int nr, int nc) {
    row_part_.resize(static_cast<std::size_t>(nr));
    col_part_.resize(static_cast<std::size_t>(nc));
    split_by_maximum_matching(m, nr, nc, match_.data(), row_part_.data(), col_part_.data());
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
      const std::size_t n = part_rows_.size() * part_cols_.size();
      if (part_.size() < n) part_.resize(n);
      const SubMatrix sub(part_.data(), a_count, b_count, transposed);
      for (int a = 0; a < a_count; ++a) {
        const double* row =
            m + static_cast<std::size_t>(part_rows_[a]) * static_cast<std::size_t>(nc);
        for (int b = 0; b < b_count; ++b) sub(a, b) = row[part_cols_[b]];
      }
      const int pr = std::min(a_count, b_count);
      const int pc = std::max(a_count, b_count);
      if (part_match_.size() < static_cast<std::size_t>(pr)) {
        part_match_.resize(static_cast<std::size_t>(pr));
      }
      jv_.solve(part_.data(), pr, pc, part_match_.data(), true);  // complete by construction
      for (int x = 0; x < pr; ++x) {
        const int y = part_match_[x];
        if (y < 0) continue;
        const int p = transposed ? part_rows_[y] : part_rows_[x];
        const int q = transposed ? part_cols_[x] : part_cols_[y];
        match_[p] = q;
      }
    }
  }

  JvSolver jv_;
  Assignment out_;
  std::vector<double> cost_of_row_;
  std::vector<double> sub_, part_;
  std::vector<int> match_, part_match_, part_rows_, part_cols_;
  std::vector<MatchingPart> row_part_, col_part_;
};

}  // namespace detail
}  // namespace agrimot
