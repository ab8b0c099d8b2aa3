#pragma once
/// \file
/// The work of solve_assignment(SparseCost) on storage kept between calls.

#include <cstddef>
#include <limits>
#include <string>
#include <utility>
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
/// A row with no other pair takes its own column and is left out; a row matched to its own column
/// is unassigned, in the Assignment and in assigned() alike.
class SparseSolver {
 public:
  /// Starts a problem of `rows` x `cols` with no pairs, and room for `max_pairs` of them.
  void reset(int rows, int cols, bool own_columns, std::size_t max_pairs) {
    own_columns_ = own_columns;
    // Grown as std::vector grows, never shrunk: a one-time solve gets the exact size, a reused
    // solver amortised growth.
    if (entries_.size() < max_pairs) entries_.resize(max_pairs);
    pairs_ = 0;
    components_.reset(rows, cols);
    solver_.reset(rows, cols);
  }

  /// Lists the allowed pair (row, col), in range, at a finite cost; at most max_pairs of them.
  void add(int row, int col, double cost) {
    Entry& e = entries_[pairs_++];
    e.row = row;
    e.col = col;
    e.cost = cost;
    components_.join(row, col);
  }

  /// Solves the problem listed since reset(). Throws InvalidArgument for a pair listed twice.
  void solve() {
    if (pairs_ == 0) return;
    components_.group();
    const int count = components_.count();
    // Component k owns the entries owned(s) for s in [first_[k], first_[k + 1]): with one
    // component, all of them as listed; else listed by component (counting sort of indices).
    if (count == 1) {
      assign_with_headroom(first_, 2, 0);
      first_[1] = static_cast<int>(pairs_);
    } else {
      sort_by_label(
          static_cast<int>(pairs_), count, [](int t) { return t; },
          [&](int t) { return components_.component_of_row(at(entries_, t).row); }, first_, fill_,
          by_component_);
    }
    const auto owned = [&](int s) -> const Entry& {
      return at(entries_, count == 1 ? s : at(by_component_, s));
    };
    for (int k = 0; k < count; ++k) {
      solver_.solve(
          components_.rows(k), components_.cols(k), own_columns_, [&](const SubMatrix& sub) {
            constexpr double inf = std::numeric_limits<double>::infinity();
            for (int s = at(first_, k); s < at(first_, k + 1); ++s) {
              const Entry& e = owned(s);
              double& cell = sub(components_.local_row(e.row), components_.local_col(e.col));
              if (cell < inf) throw_listed_twice(e);
              cell = e.cost;
            }
          });
    }
  }

  /// Number of pairs assigned by solve().
  int assigned_count() const { return solver_.assigned_count(); }
  /// The k-th pair assigned by solve(), (row, col).
  const std::pair<int, int>& assigned(int k) const { return solver_.assigned(k); }

  /// The answer of solve(), with its total cost; the solver is then to be reset.
  Assignment finish() { return solver_.finish(false); }

 private:
  /// An allowed pair.
  struct Entry {
    int row = 0;
    int col = 0;
    double cost = 0.0;
  };

  [[noreturn]] static void throw_listed_twice(const Entry& e) {
    throw InvalidArgument("solve_assignment: SparseCost lists pair (" + std::to_string(e.row) +
                          ", " + std::to_string(e.col) + ") twice");
  }

  bool own_columns_ = false;
  std::size_t pairs_ = 0;  ///< pairs listed, at the front of entries_
  std::vector<Entry> entries_;
  std::vector<int> by_component_, first_, fill_;
  BipartiteComponents components_;
  SubproblemSolver solver_;
};

}  // namespace detail
}  // namespace agrimot
