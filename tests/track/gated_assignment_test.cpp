// The tracker's assignment passes (detail::GatedAssignment) against solve_assignment(SparseCost)
// on the problem the tracker poses: every track a row in id order, detections as columns, under
// GatePolicy::unassigned_cost the costs lowered by the gate and one zero-cost column per track.
// Small integer costs make ties common, where any difference in how the two break them shows.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <random>
#include <vector>

#include <agrimot/assign/solve_assignment.hpp>
#include <agrimot/track/detail/gated_assignment.hpp>

namespace {

using agrimot::GatePolicy;

struct Problem {
  int rows = 0;
  int cols = 0;
  std::vector<std::uint64_t> keys;  ///< per row, distinct
  struct Pair {
    int row, col;
    double cost;
  };
  std::vector<Pair> pairs;
};

/// Rows with distinct keys in random order; each (row, col) a pair with probability `density`,
/// cost an integer in [0, 9]: a gate of 7 leaves out 8 and 9, and under unassigned_cost a pair
/// at the gate costs as much as the dummy.
Problem random_problem(std::mt19937& rng, int rows, int cols, double density) {
  Problem p;
  p.rows = rows;
  p.cols = cols;
  p.keys.resize(static_cast<std::size_t>(rows));
  std::iota(p.keys.begin(), p.keys.end(), std::uint64_t{100});
  std::shuffle(p.keys.begin(), p.keys.end(), rng);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_int_distribution<int> cost(0, 9);
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      if (unit(rng) < density) p.pairs.push_back({r, c, static_cast<double>(cost(rng))});
    }
  }
  std::shuffle(p.pairs.begin(), p.pairs.end(), rng);
  return p;
}

/// One pass as the reference tracker (tests/track/reference_tracker.hpp) makes it, updating the
/// matches of rows and columns.
void reference_pass(const Problem& p, double gate, GatePolicy policy, std::vector<int>& row_match,
                    std::vector<int>& col_match) {
  std::vector<int> rank(static_cast<std::size_t>(p.rows));  // row -> place in key order
  std::vector<int> by_key(static_cast<std::size_t>(p.rows));
  std::iota(by_key.begin(), by_key.end(), 0);
  std::sort(by_key.begin(), by_key.end(), [&](int a, int b) {
    return p.keys[static_cast<std::size_t>(a)] < p.keys[static_cast<std::size_t>(b)];
  });
  for (int k = 0; k < p.rows; ++k)
    rank[static_cast<std::size_t>(by_key[static_cast<std::size_t>(k)])] = k;
  agrimot::SparseCost problem;
  problem.rows = p.rows;
  problem.cols = p.cols;
  const double shift = policy == GatePolicy::unassigned_cost ? gate : 0.0;
  for (const auto& e : p.pairs) {
    if (e.cost <= gate && row_match[static_cast<std::size_t>(e.row)] == -1 &&
        col_match[static_cast<std::size_t>(e.col)] == -1) {
      problem.entries.push_back({rank[static_cast<std::size_t>(e.row)], e.col, e.cost - shift});
    }
  }
  if (policy == GatePolicy::unassigned_cost) {
    for (int k = 0; k < p.rows; ++k) {
      if (row_match[static_cast<std::size_t>(by_key[static_cast<std::size_t>(k)])] == -1) {
        problem.entries.push_back({k, p.cols + k, 0.0});
      }
    }
    problem.cols += p.rows;
  }
  const agrimot::Assignment a = agrimot::solve_assignment(problem);
  for (int k = 0; k < p.rows; ++k) {
    const int j = a.row_to_col[static_cast<std::size_t>(k)];
    if (j >= 0 && j < p.cols) {
      const int row = by_key[static_cast<std::size_t>(k)];
      row_match[static_cast<std::size_t>(row)] = j;
      col_match[static_cast<std::size_t>(j)] = row;
    }
  }
}

}  // namespace

TEST_CASE("the assignment passes of the tracker answer as solve_assignment does, ties included") {
  std::mt19937 rng(2027);
  std::uniform_int_distribution<int> small(1, 12);
  std::uniform_int_distribution<int> large(50, 90);     // beyond 64 rows: sorted, not inserted
  agrimot::detail::GatedAssignment<double> assignment;  // reused, as in the tracker
  for (int trial = 0; trial < 600; ++trial) {
    const bool big = trial % 10 == 9;
    const int rows = big ? large(rng) : small(rng);
    const int cols = big ? large(rng) : small(rng);
    const double density = big ? 0.04 : 0.05 + 0.6 * (trial % 7) / 6.0;
    const Problem p = random_problem(rng, rows, cols, density);
    const GatePolicy policy = trial % 2 == 0 ? GatePolicy::forbid : GatePolicy::unassigned_cost;
    CAPTURE(trial, rows, cols, density, static_cast<int>(policy));

    // The tracker makes a row only for a track with a candidate pair, in the order it meets
    // them; a track without one stays unmatched either way.
    std::vector<int> row_of(static_cast<std::size_t>(rows), -1);
    std::vector<int> track_of;
    assignment.reset(cols);
    for (const auto& e : p.pairs) {
      int& row = row_of[static_cast<std::size_t>(e.row)];
      if (row < 0) {
        row = assignment.add_row(p.keys[static_cast<std::size_t>(e.row)]);
        track_of.push_back(e.row);
      }
      assignment.add(row, e.col, e.cost);
    }
    std::vector<int> row_match(static_cast<std::size_t>(rows), -1);
    std::vector<int> col_match(static_cast<std::size_t>(cols), -1);
    const auto check_same = [&] {
      for (int t = 0; t < rows; ++t) {
        const int row = row_of[static_cast<std::size_t>(t)];
        CHECK((row < 0 ? -1 : assignment.row_to_col(row)) ==
              row_match[static_cast<std::size_t>(t)]);
      }
      for (int c = 0; c < cols; ++c) {
        const int row = assignment.col_to_row(c);
        CHECK((row < 0 ? -1 : track_of[static_cast<std::size_t>(row)]) ==
              col_match[static_cast<std::size_t>(c)]);
      }
    };
    assignment.solve_pass(7.0, policy);
    reference_pass(p, 7.0, policy, row_match, col_match);
    check_same();
    assignment.solve_pass(8.0, GatePolicy::forbid);  // a recovery pass over what is left
    reference_pass(p, 8.0, GatePolicy::forbid, row_match, col_match);
    check_same();
  }
}
