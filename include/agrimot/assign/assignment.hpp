#pragma once
/// \file
/// The result of a linear assignment: which column each row got, and what it cost.

#include <vector>

namespace agrimot {

/// A (partial) matching of the rows and columns of a cost matrix. The two index vectors are
/// inverse to each other; -1 marks a row or column left unassigned.
struct Assignment {
  std::vector<int> row_to_col;  ///< Column of each row, -1 = unassigned.
  std::vector<int> col_to_row;  ///< Row of each column, -1 = unassigned.
  double total_cost = 0.0;      ///< Sum of the costs of the assigned pairs, in row order.
};

}  // namespace agrimot
