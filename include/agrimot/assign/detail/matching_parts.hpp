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
    // column is matched, or the matching would not be maximum. Then the same from the free
    // columns; it cannot meet the first search without an augmenting path.
    search(
        surplus_rows, rows, cols, allowed, [&](int i) { return row_to_col[i]; },
        [&](int j) { return at(col_to_row_, j); }, row_part_, col_part_);
    search(
        surplus_cols, cols, rows, [&](int j, int i) { return allowed(i, j); },
        [&](int j) { return at(col_to_row_, j); }, [&](int i) { return row_to_col[i]; }, col_part_,
        row_part_);
  }

  /// Part of row i of the last split().
  MatchingPart row_part(int i) const { return at(row_part_, i); }
  /// Part of column j of the last split().
  MatchingPart col_part(int j) const { return at(col_part_, j); }

 private:
  /// One alternating breadth-first search, written for rows and columns alike: from the free
  /// nodes of side A (a_count of them, a_match(a) = -1) over allowed(a, b) to side B, and from a
  /// reached b back along its matched pair b_match(b) to A; whatever it reaches, still in
  /// `perfect`, is labelled `part`.
  template <class Allowed, class AMatch, class BMatch>
  void search(MatchingPart part, int a_count, int b_count, Allowed allowed, AMatch a_match,
              BMatch b_match, std::vector<MatchingPart>& a_part,
              std::vector<MatchingPart>& b_part) {
    queue_.clear();
    for (int a = 0; a < a_count; ++a) {
      if (a_match(a) < 0) {
        at(a_part, a) = part;
        queue_.push_back(a);
      }
    }
    for (std::size_t q = 0; q < queue_.size(); ++q) {
      const int a = queue_[q];
      for (int b = 0; b < b_count; ++b) {
        if (!allowed(a, b) || at(b_part, b) != perfect) continue;
        at(b_part, b) = part;
        const int next = b_match(b);
        if (next >= 0 && at(a_part, next) == perfect) {
          at(a_part, next) = part;
          queue_.push_back(next);
        }
      }
    }
  }

  std::vector<int> col_to_row_, queue_;
  std::vector<MatchingPart> row_part_, col_part_;
};

}  // namespace detail
}  // namespace agrimot
