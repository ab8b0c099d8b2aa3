#pragma once
/// \file
/// The maximum-score one-to-one matching of one frame's boxes that the MOT metrics share.

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "agrimot/eval/detail/scipy_compatible_lsap.hpp"

namespace agrimot {
namespace detail {

/// Matches one frame's ground-truth boxes (rows) to tracker boxes (columns) so that the summed
/// score is largest, exactly as TrackEval's linear_sum_assignment(-score) does, ties included:
/// every pair may be matched, zero-score pairs included, and the caller decides which matched
/// pairs count. Each scored entry carries the index of its BoxOverlap; unscored entries have score
/// 0 and no overlap. Buffers are kept from frame to frame.
class FrameMatcher {
 public:
  /// Sizes the buffers for frames of up to rows x cols boxes.
  void reserve(std::size_t rows, std::size_t cols) {
    cost_.resize(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(cols));
    overlap_.resize(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(cols));
    matched_.reserve(rows);
  }

  /// Starts a frame of rows x cols boxes, every score 0 (cost -0.0, TrackEval's -score).
  void reset(std::size_t rows, std::size_t cols) {
    rows_ = static_cast<Eigen::Index>(rows);
    cols_ = static_cast<Eigen::Index>(cols);
    cost_.topLeftCorner(rows_, cols_).setConstant(-0.0);
    overlap_.topLeftCorner(rows_, cols_).setConstant(-1);
  }

  /// Gives (row, col) the score `score`, coming from overlap number `overlap`.
  void set(int row, int col, double score, std::size_t overlap) {
    cost_(row, col) = -score;
    overlap_(row, col) = static_cast<Eigen::Index>(overlap);
  }

  /// Solves the frame. Afterwards matched_overlap(row) is the overlap that row was matched
  /// through, or -1 when it was left unmatched or matched to a column it does not overlap.
  void solve() {
    lsap_.solve(cost_.topLeftCorner(rows_, cols_));
    matched_.assign(static_cast<std::size_t>(rows_), -1);
    for (Eigen::Index i = 0; i < rows_; ++i) {
      const int j = lsap_.row_to_col()[static_cast<std::size_t>(i)];
      if (j >= 0) matched_[static_cast<std::size_t>(i)] = overlap_(i, j);
    }
  }

  /// See solve().
  Eigen::Index matched_overlap(Eigen::Index row) const {
    return matched_[static_cast<std::size_t>(row)];
  }

  /// The score (row, col) was given.
  double score(Eigen::Index row, Eigen::Index col) const { return -cost_(row, col); }

 private:
  Eigen::MatrixXd cost_;  // negated scores
  Eigen::Matrix<Eigen::Index, Eigen::Dynamic, Eigen::Dynamic> overlap_;
  std::vector<Eigen::Index> matched_;
  ScipyCompatibleLsap lsap_;
  Eigen::Index rows_ = 0;
  Eigen::Index cols_ = 0;
};

}  // namespace detail
}  // namespace agrimot
