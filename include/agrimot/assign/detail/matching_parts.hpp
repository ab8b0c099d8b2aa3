#pragma once
/// \file
/// The split of an assignment problem along a maximum matching into parts that can each be
/// assigned completely (the coarse Dulmage–Mendelsohn decomposition).

#include <algorithm>
#include <cstddef>
#include <limits>
#include <vector>

namespace agrimot {
namespace detail {

/// Part of a row or column in split_by_maximum_matching().
enum MatchingPart : int {
  surplus_rows = 0,  ///< rows some maximum matching leaves free, and the columns they reach
  surplus_cols = 1,  ///< columns some maximum matching leaves free, and the rows they reach
  perfect = 2,       ///< the rest, matched perfectly to each other by every maximum matching
};

/// Labels the rows and columns of the row-major rows x cols matrix `c` (+inf = forbidden) by part,
/// given any maximum-cardinality matching `col_of_row` (-1 = unmatched).
///
/// Every maximum matching pairs rows and columns of the same part only, assigns all columns of
/// surplus_rows, all rows of surplus_cols and everything in perfect, and any such choice is a
/// maximum matching. So a maximum-cardinality assignment of minimum cost is the union of
/// minimum-cost complete assignments of the three parts, each solvable by complete-case methods.
/// Labels come from alternating breadth-first searches from the free rows and the free columns
/// (A. L. Dulmage and N. S. Mendelsohn, "Coverings of bipartite graphs", Canad. J. Math. 10, 1958).
inline void split_by_maximum_matching(const double* c, int rows, int cols, const int* col_of_row,
                                      MatchingPart* row_part, MatchingPart* col_part) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  const auto at = [&](int i, int j) {
    return c[static_cast<std::size_t>(i) * static_cast<std::size_t>(cols) +
             static_cast<std::size_t>(j)];
  };
  std::vector<int> row_of_col(static_cast<std::size_t>(cols), -1);
  for (int i = 0; i < rows; ++i) {
    if (col_of_row[i] >= 0) row_of_col[col_of_row[i]] = i;
  }
  std::fill(row_part, row_part + rows, perfect);
  std::fill(col_part, col_part + cols, perfect);
  std::vector<int> queue;

  // Free rows, over allowed pairs to columns, back along matched pairs to rows. A reached column
  // is matched, or the matching would not be maximum.
  for (int i = 0; i < rows; ++i) {
    if (col_of_row[i] < 0) {
      row_part[i] = surplus_rows;
      queue.push_back(i);
    }
  }
  for (std::size_t q = 0; q < queue.size(); ++q) {
    const int i = queue[q];
    for (int j = 0; j < cols; ++j) {
      if (!(at(i, j) < inf) || col_part[j] != perfect) continue;
      col_part[j] = surplus_rows;
      const int r = row_of_col[j];
      if (r >= 0 && row_part[r] == perfect) {
        row_part[r] = surplus_rows;
        queue.push_back(r);
      }
    }
  }

  // The same from the free columns; it cannot meet the first search without an augmenting path.
  queue.clear();
  for (int j = 0; j < cols; ++j) {
    if (row_of_col[j] < 0) {
      col_part[j] = surplus_cols;
      queue.push_back(j);
    }
  }
  for (std::size_t q = 0; q < queue.size(); ++q) {
    const int j = queue[q];
    for (int i = 0; i < rows; ++i) {
      if (!(at(i, j) < inf) || row_part[i] != perfect) continue;
      row_part[i] = surplus_cols;
      const int k = col_of_row[i];
      if (k >= 0 && col_part[k] == perfect) {
        col_part[k] = surplus_cols;
        queue.push_back(k);
      }
    }
  }
}

}  // namespace detail
}  // namespace agrimot
