#pragma once
/// \file
/// How well the world model locates the fruit: its tracks matched one to one to the ground-truth
/// fruit centres in 3D, the localisation error and the false positives and misses that remain.

#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "agrimot/assign/solve_assignment.hpp"
#include "agrimot/core/error.hpp"

namespace agrimot {

/// A one-to-one matching of track positions to fruit centres.
struct FruitMatching {
  std::vector<int> track_to_fruit;  ///< per track: its fruit, -1 = false positive
  std::vector<int> fruit_to_track;  ///< per fruit: its track, -1 = missed
  /// Mean distance (metres) of the matched pairs; NaN when there is none.
  double mean_error = std::numeric_limits<double>::quiet_NaN();
  std::size_t pairs = 0;
};

/// Matches `tracks` to `fruits` so that as many pairs as possible lie within `gate` (metres) and,
/// among those matchings, the summed distance is least (solve_assignment); farther pairs are
/// never matched. Throws InvalidArgument for a non-finite position or a gate that is not > 0.
inline FruitMatching match_fruits(const std::vector<Eigen::Vector3d>& tracks,
                                  const std::vector<Eigen::Vector3d>& fruits, double gate) {
  if (!(std::isfinite(gate) && gate > 0)) {
    throw InvalidArgument("match_fruits: gate must be finite and > 0");
  }
  const auto rows = static_cast<Eigen::Index>(tracks.size());
  const auto cols = static_cast<Eigen::Index>(fruits.size());
  Eigen::MatrixXd cost(rows, cols);
  for (Eigen::Index i = 0; i < rows; ++i) {
    for (Eigen::Index j = 0; j < cols; ++j) {
      const double d =
          (tracks[static_cast<std::size_t>(i)] - fruits[static_cast<std::size_t>(j)]).norm();
      if (!std::isfinite(d)) throw InvalidArgument("match_fruits: non-finite position");
      cost(i, j) = d <= gate ? d : std::numeric_limits<double>::infinity();
    }
  }
  FruitMatching m;
  m.track_to_fruit.assign(tracks.size(), -1);
  m.fruit_to_track.assign(fruits.size(), -1);
  if (rows == 0 || cols == 0) return m;
  const Assignment a = solve_assignment(cost);
  double sum = 0;
  for (Eigen::Index i = 0; i < rows; ++i) {
    const int j = a.row_to_col[static_cast<std::size_t>(i)];
    if (j < 0 || !std::isfinite(cost(i, j))) continue;
    m.track_to_fruit[static_cast<std::size_t>(i)] = j;
    m.fruit_to_track[static_cast<std::size_t>(j)] = static_cast<int>(i);
    sum += cost(i, j);
    ++m.pairs;
  }
  if (m.pairs > 0) m.mean_error = sum / static_cast<double>(m.pairs);
  return m;
}

}  // namespace agrimot
