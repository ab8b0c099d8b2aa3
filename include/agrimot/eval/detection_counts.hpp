#pragma once
/// \file
/// Detection precision and recall at IoU 0.5 with one-to-one matching (paper, §2.5).

#include <Eigen/Core>
#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

#include "agrimot/core/box.hpp"
#include "agrimot/eval/detail/scipy_compatible_lsap.hpp"

namespace agrimot {

/// True positives, false positives and false negatives of 2D detections against ground truth.
struct DetectionCounts {
  std::int64_t tp = 0;
  std::int64_t fp = 0;
  std::int64_t fn = 0;

  /// P = TP / (TP + FP); 0 when there are no detections.
  double precision() const {
    return static_cast<double>(tp) / std::max(1.0, static_cast<double>(tp + fp));
  }
  /// R = TP / (TP + FN); 0 when there is no ground truth.
  double recall() const {
    return static_cast<double>(tp) / std::max(1.0, static_cast<double>(tp + fn));
  }

  DetectionCounts& operator+=(const DetectionCounts& o) {
    tp += o.tp;
    fp += o.fp;
    fn += o.fn;
    return *this;
  }
};

/// Matches one frame's detections to its ground-truth boxes one to one, at IoU >= threshold
/// (with TrackEval's ε tolerance), so that the summed IoU of the matches is largest: the
/// detection part of CLEAR-MOT's matching, ties resolved as SciPy resolves them. Each match is a
/// TP, every other detection a FP, every other ground-truth box a FN.
inline DetectionCounts match_detections(const std::vector<Boxd>& gt,
                                        const std::vector<Boxd>& detections,
                                        double threshold = 0.5) {
  const double min_iou = threshold - std::numeric_limits<double>::epsilon();
  Eigen::MatrixXd cost = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(gt.size()),
                                               static_cast<Eigen::Index>(detections.size()));
  for (Eigen::Index i = 0; i < cost.rows(); ++i) {
    for (Eigen::Index j = 0; j < cost.cols(); ++j) {
      const double s =
          iou(gt[static_cast<std::size_t>(i)], detections[static_cast<std::size_t>(j)]);
      if (s >= min_iou) cost(i, j) = -s;
    }
  }
  std::int64_t tp = 0;
  if (cost.size() > 0) {
    detail::ScipyCompatibleLsap lsap;
    lsap.solve(cost);
    for (Eigen::Index i = 0; i < cost.rows(); ++i) {
      const int j = lsap.row_to_col()[static_cast<std::size_t>(i)];
      if (j >= 0 && cost(i, j) < 0) ++tp;
    }
  }
  return {tp, static_cast<std::int64_t>(detections.size()) - tp,
          static_cast<std::int64_t>(gt.size()) - tp};
}

}  // namespace agrimot
