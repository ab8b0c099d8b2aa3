#pragma once
/// \file
/// Independent references for the assignment tests: exhaustive enumeration for small matrices,
/// Bellman–Ford successive shortest paths for medium ones, and a consistency check of an answer.

#include <Eigen/Core>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "agrimot/assign/assignment.hpp"

namespace agrimot_test {

constexpr double inf = std::numeric_limits<double>::infinity();

/// Cardinality and cost of an assignment; the better one has more pairs, then less cost.
struct Optimum {
  int pairs = 0;
  double cost = 0.0;
};

namespace detail {
inline void enumerate(const Eigen::MatrixXd& c, int i, std::vector<bool>& used, Optimum partial,
                      Optimum& best) {
  if (i == c.rows()) {
    if (partial.pairs > best.pairs || (partial.pairs == best.pairs && partial.cost < best.cost)) {
      best = partial;
    }
    return;
  }
  enumerate(c, i + 1, used, partial, best);  // row i unassigned
  for (int j = 0; j < c.cols(); ++j) {
    if (used[j] || !(c(i, j) < inf)) continue;
    used[j] = true;
    enumerate(c, i + 1, used, {partial.pairs + 1, partial.cost + c(i, j)}, best);
    used[j] = false;
  }
}
}  // namespace detail

/// Best partial injection of rows into columns over allowed pairs, by trying every one.
inline Optimum brute_force(const Eigen::MatrixXd& c) {
  std::vector<bool> used(c.cols(), false);
  Optimum best;
  detail::enumerate(c, 0, used, {}, best);
  return best;
}

/// Maximum-cardinality minimum-cost assignment by successive shortest paths in the residual
/// graph, each path found by Bellman–Ford from all free rows (no dual potentials, no Dijkstra).
inline Optimum bellman_ford_ssp(const Eigen::MatrixXd& c) {
  const int rows = static_cast<int>(c.rows());
  const int cols = static_cast<int>(c.cols());
  std::vector<int> col_of(rows, -1), row_of(cols, -1);
  Optimum result;
  while (true) {
    std::vector<double> dr(rows, inf), dc(cols, inf);
    std::vector<int> pred(cols, -1);
    for (int i = 0; i < rows; ++i) {
      if (col_of[i] < 0) dr[i] = 0.0;
    }
    for (bool changed = true; changed;) {
      changed = false;
      for (int i = 0; i < rows; ++i) {
        const double di = dr[i];
        if (!(di < inf)) continue;
        for (int j = 0; j < cols; ++j) {
          if (col_of[i] == j || !(c(i, j) < inf)) continue;
          if (di + c(i, j) < dc[j]) {
            dc[j] = di + c(i, j);
            pred[j] = i;
            changed = true;
          }
        }
      }
      for (int j = 0; j < cols; ++j) {
        const int r = row_of[j];
        if (r < 0 || !(dc[j] < inf)) continue;
        if (dc[j] - c(r, j) < dr[r]) {
          dr[r] = dc[j] - c(r, j);
          changed = true;
        }
      }
    }
    int sink = -1;
    for (int j = 0; j < cols; ++j) {
      if (row_of[j] < 0 && dc[j] < inf && (sink < 0 || dc[j] < dc[sink])) {
        sink = j;
      }
    }
    if (sink < 0) break;
    for (int j = sink; j >= 0;) {
      const int i = pred[j];
      const int previous = col_of[i];
      col_of[i] = j;
      row_of[j] = i;
      j = previous;
    }
  }
  for (int i = 0; i < rows; ++i) {
    const int j = col_of[i];
    if (j < 0) continue;
    ++result.pairs;
    result.cost += c(i, j);
  }
  return result;
}

/// Empty when `a` is a well-formed answer for `c`: the two index vectors inverse to each other,
/// only allowed pairs, and total_cost the row-order sum of the assigned entries; else the problem.
inline std::string inconsistency(const agrimot::Assignment& a, const Eigen::MatrixXd& c) {
  std::ostringstream why;
  if (a.row_to_col.size() != static_cast<std::size_t>(c.rows()) ||
      a.col_to_row.size() != static_cast<std::size_t>(c.cols())) {
    return "index vectors have the wrong sizes";
  }
  double sum = 0.0;
  for (int i = 0; i < c.rows(); ++i) {
    const int j = a.row_to_col[i];
    if (j < -1 || j >= c.cols()) return "row_to_col out of range";
    if (j < 0) continue;
    if (a.col_to_row[j] != i) return "col_to_row is not the inverse";
    if (!(c(i, j) < inf)) return "a forbidden pair is assigned";
    sum += c(i, j);
  }
  for (int j = 0; j < c.cols(); ++j) {
    const int i = a.col_to_row[j];
    if (i < -1 || i >= c.rows()) return "col_to_row out of range";
    if (i >= 0 && a.row_to_col[i] != j) return "row_to_col is not the inverse";
  }
  if (sum != a.total_cost) {
    why << "total_cost " << a.total_cost << " != sum of assigned entries " << sum;
    return why.str();
  }
  return {};
}

/// Number of assigned rows.
inline int pairs(const agrimot::Assignment& a) {
  int n = 0;
  for (const int j : a.row_to_col) n += j >= 0 ? 1 : 0;
  return n;
}

}  // namespace agrimot_test
