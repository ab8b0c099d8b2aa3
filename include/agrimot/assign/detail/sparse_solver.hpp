#pragma once
/// \file
/// The work of solve_assignment(SparseCost) on storage kept between calls.

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "agrimot/assign/assignment.hpp"
#include "agrimot/assign/detail/components.hpp"
#include "agrimot/assign/detail/subproblem_solver.hpp"
#include "agrimot/core/detail/int_index.hpp"
#include "agrimot/core/detail/vector_headroom.hpp"
#include "agrimot/core/error.hpp"

namespace agrimot {
namespace detail {

/// Minimum-cost assignment of a rows x cols matrix given by its allowed pairs: each connected
/// component of the pairs is one sub-problem, its rows and columns in increasing order, solved by
/// SubproblemSolver. solve_assignment(SparseCost) is one use; a caller that solves a problem
/// every frame keeps one solver, which then allocates only when a problem outgrows earlier ones.
///
/// With `own_columns`, the matrix has one more column per row, row i's at cols + i, allowed for
/// row i only and at cost 0, as if listed: a row may stay unassigned at cost 0. Such a column
/// joins only its row's component and comes after the component's other columns, in row order,
/// so each sub-problem is the one solve_assignment poses on the matrix with those columns listed.
/// A row with no other pair takes its own column; it is left out, and row_to_col() says -1 for
/// it as for any row matched to its own column.
class SparseSolver {
 public:
  /// Starts a problem of `rows` x `cols` with no pairs.
  void reset(int rows, int cols, bool own_columns) {
    own_columns_ = own_columns;
    entries_.clear();
    components_.reset(rows, cols);
    solver_.reset(rows, cols);
  }

  /// Lists the allowed pair (row, col), in range, at a finite cost.
  void add(int row, int col, double cost) {
    entries_.emplace_back(row, col, cost);
    components_.join(row, col);
  }

  /// Solves the problem listed since reset(). Throws InvalidArgument for a pair listed twice.
  void solve() {
    if (entries_.empty()) return;
    components_.group();
    const int count = components_.count();
    // Component k owns the entries [first_[k], first_[k + 1]) of `owned`: with one component,
    // all of them as listed; else sorted by component (counting sort).
    const Entry* owned = entries_.data();
    assign_with_headroom(first_, static_cast<std::size_t>(count) + 1, 0);
    if (count == 1) {
      first_[1] = static_cast<int>(entries_.size());
    } else {
      const auto component_of = [&](const Entry& e) { return components_.component_of_row(e.row); };
      for (const Entry& e : entries_) ++at(first_, component_of(e) + 1);
      for (int k = 0; k < count; ++k) at(first_, k + 1) += at(first_, k);
      resize_with_headroom(fill_, static_cast<std::size_t>(count));
      std::copy(first_.begin(), first_.end() - 1, fill_.begin());
      resize_with_headroom(by_component_, entries_.size());
      for (const Entry& e : entries_) at(by_component_, at(fill_, component_of(e))++) = e;
      owned = by_component_.data();
    }
    for (int k = 0; k < count; ++k) {
      solver_.solve(
          components_.rows(k), components_.cols(k), own_columns_, [&](const SubMatrix& sub) {
            constexpr double inf = std::numeric_limits<double>::infinity();
            for (int s = at(first_, k); s < at(first_, k + 1); ++s) {
              const Entry& e = owned[s];
              double& cell = sub(components_.local_row(e.row), components_.local_col(e.col));
              if (cell < inf) throw_listed_twice(e);
              cell = e.cost;
            }
          });
    }
  }

  /// Column of a row after solve(), -1 = unassigned.
  int row_to_col(int row) const { return at(solver_.assignment().row_to_col, row); }
  /// Row of a column after solve(), -1 = unassigned.
  int col_to_row(int col) const { return at(solver_.assignment().col_to_row, col); }

  /// The answer of solve(), with its total cost; the solver is then to be reset.
  Assignment finish() { return solver_.finish(false); }

 private:
  /// An allowed pair, constructed in place.
  struct Entry {
    Entry() = default;
    Entry(int r, int c, double x) : row(r), col(c), cost(x) {}
    int row = 0;
    int col = 0;
    double cost = 0.0;
  };

  [[noreturn]] static void throw_listed_twice(const Entry& e) {
    throw InvalidArgument("solve_assignment: SparseCost lists pair (" + std::to_string(e.row) +
                          ", " + std::to_string(e.col) + ") twice");
  }

  bool own_columns_ = false;
  std::vector<Entry> entries_, by_component_;
  std::vector<int> first_, fill_;
  BipartiteComponents components_;
  SubproblemSolver solver_;
};

}  // namespace detail
}  // namespace agrimot
