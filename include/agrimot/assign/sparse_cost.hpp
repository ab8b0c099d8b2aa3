#pragma once
/// \file
/// A cost matrix given by its allowed pairs only.

#include <vector>

namespace agrimot {

/// A rows x cols cost matrix listed by its allowed pairs, for callers that never build the dense
/// matrix (say 100,000 tracks gated against 200 detections). Pairs not listed are forbidden, as
/// is a listed pair of cost +inf; a pair may be listed once.
struct SparseCost {
  /// One allowed pair and its cost.
  struct Entry {
    int row;
    int col;
    double cost;
  };

  int rows = 0;
  int cols = 0;
  std::vector<Entry> entries;
};

}  // namespace agrimot
