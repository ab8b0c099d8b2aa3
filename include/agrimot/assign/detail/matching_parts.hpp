#pragma once
/// \file
/// The split of an assignment problem along a maximum matching into parts that can each be
/// assigned completely (the coarse Dulmage–Mendelsohn decomposition).

#include <algorithm>
#include <cstddef>
#include <limits>
#include <vector>

#include "agrimot/core/detail/int_index.hpp"
#include "agrimot/core/detail/vector_headroom.hpp"

namespace agrimot {
namespace detail {

/// Part of a row or column in MatchingSplit.
enum MatchingPart : int {
  surplus_rows = 0,  ///< rows some maximum matching leaves free, and the columns they reach
  surplus_cols = 1,  ///< columns some maximum matching leaves free, and the rows they reach
  perfect = 2,       ///< the rest, matched perfectly to each other by every maximum matching
};

/// The parts of the rows and columns of one matrix, with storage kept between calls.
///
/// Every maximum matching pairs rows and columns of the same part only, assigns all columns of
/// surplus_rows, all rows of surplus_cols and everything in perfect, and any such choice is a
/// maximum matching. So a maximum-cardinality assignment of minimum cost is the union of
/// minimum-cost complete assignments of the three parts, each solvable by complete-case methods.
/// The labels do not depend on the maximum matching they start from. They come from alternating
/// breadth-first searches from the free rows and the free columns (A. L. Dulmage and
/// N. S. Mendelsohn, "Coverings of bipartite graphs", Canad. J. Math. 10, 1958).
class MatchingSplit {
 public:
  /// Labels the rows and columns of the row-major rows x cols matrix `c` (+inf = forbidden) by
  /// part, given any maximum-cardinality matching `row_to_col` (-1 = unmatched).
  void split(const double* c, int rows, int cols, const int* row_to_col) {
    constexpr double inf = std::numeric_limits<double>::infinity();
    const auto allowed = [&](int i, int j) {
      return c[static_cast<std::size_t>(i) * static_cast<std::size_t>(cols) +
               static_cast<std::size_t>(j)] < inf;
    };
    assign_with_headroom(col_to_row_, static_cast<std::size_t>(cols), -1);
    for (int i = 0; i < rows; ++i) {
      if (row_to_col[i] >= 0) at(col_to_row_, row_to_col[i]) = i;
    }
    assign_with_headroom(row_part_, static_cast<std::size_t>(rows), perfect);
    assign_with_headroom(col_part_, static_cast<std::size_t>(cols), perfect);

    // Free rows, over allowed pairs to columns, back along matched pairs to rows. A reached
    // column is matched, or the matching would not be maximum.
    queue_.clear();
    for (int i = 0; i < rows; ++i) {
      if (row_to_col[i] < 0) {
        at(row_part_, i) = surplus_rows;
        queue_.push_back(i);
      }
    }
    for (std::size_t q = 0; q < queue_.size(); ++q) {
      const int i = queue_[q];
      for (int j = 0; j < cols; ++j) {
        if (!allowed(i, j) || at(col_part_, j) != perfect) continue;
        at(col_part_, j) = surplus_rows;
        const int r = at(col_to_row_, j);
        if (r >= 0 && at(row_part_, r) == perfect) {
          at(row_part_, r) = surplus_rows;
          queue_.push_back(r);
        }
      }
    }

    // The same from the free columns; it cannot meet the first search without an augmenting
    // path.
    queue_.clear();
    for (int j = 0; j < cols; ++j) {
      if (at(col_to_row_, j) < 0) {
        at(col_part_, j) = surplus_cols;
        queue_.push_back(j);
      }
    }
    for (std::size_t q = 0; q < queue_.size(); ++q) {
      const int j = queue_[q];
      for (int i = 0; i < rows; ++i) {
        if (!allowed(i, j) || at(row_part_, i) != perfect) continue;
        at(row_part_, i) = surplus_cols;
        const int k = row_to_col[i];
        if (k >= 0 && at(col_part_, k) == perfect) {
          at(col_part_, k) = surplus_cols;
          queue_.push_back(k);
        }
      }
    }
  }

  /// Part of row i of the last split().
  MatchingPart row_part(int i) const { return at(row_part_, i); }
  /// Part of column j of the last split().
  MatchingPart col_part(int j) const { return at(col_part_, j); }

 private:
  std::vector<int> col_to_row_, queue_;
  std::vector<MatchingPart> row_part_, col_part_;
};

}  // namespace detail
}  // namespace agrimot
