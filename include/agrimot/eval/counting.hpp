#pragma once
/// \file
/// Counting errors of a world model against the ground truth: MPE and MAPE (paper, eqs. 3-4).

#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "agrimot/core/error.hpp"
#include "agrimot/eval/frame_boxes.hpp"

namespace agrimot {

/// Mean percentage error and mean absolute percentage error over a run of frames.
struct CountErrors {
  double mpe = std::numeric_limits<double>::quiet_NaN();   ///< 100/n sum (A - P) / A
  double mape = std::numeric_limits<double>::quiet_NaN();  ///< 100/n sum |A - P| / A
  std::size_t frames = 0;  ///< n: frames with A > 0; 0 means both errors are undefined (NaN)
};

/// MPE and MAPE of the predicted counts P against the actual counts A, frame by frame. A frame
/// with A = 0 has no percentage error and is left out of the mean. Positive MPE means
/// under-counting. Throws InvalidArgument when the sizes differ or a count is negative.
inline CountErrors count_errors(const std::vector<int>& actual, const std::vector<int>& predicted) {
  if (actual.size() != predicted.size()) {
    throw InvalidArgument("count_errors: " + std::to_string(actual.size()) + " actual counts but " +
                          std::to_string(predicted.size()) + " predicted");
  }
  double sum = 0, abs_sum = 0;
  CountErrors e;
  for (std::size_t i = 0; i < actual.size(); ++i) {
    if (actual[i] < 0 || predicted[i] < 0) throw InvalidArgument("count_errors: negative count");
    if (actual[i] == 0) continue;
    const double rel = static_cast<double>(actual[i] - predicted[i]) / actual[i];
    sum += rel;
    abs_sum += std::fabs(rel);
    ++e.frames;
  }
  if (e.frames > 0) {
    e.mpe = 100.0 * sum / static_cast<double>(e.frames);
    e.mape = 100.0 * abs_sum / static_cast<double>(e.frames);
  }
  return e;
}

/// The actual count of every frame t: the distinct ground-truth ids seen in frames 1 ... t.
inline std::vector<int> seen_object_counts(const FrameBoxes& gt) {
  std::vector<char> seen(static_cast<std::size_t>(gt.num_ids()), 0);
  std::vector<int> counts(gt.num_frames(), 0);
  int n = 0;
  for (std::size_t t = 0; t < gt.num_frames(); ++t) {
    for (std::size_t k = gt.offset(t); k < gt.offset(t) + gt.count(t); ++k) {
      char& s = seen[static_cast<std::size_t>(gt.ids()[k])];
      if (!s) ++n;
      s = 1;
    }
    counts[t] = n;
  }
  return counts;
}

}  // namespace agrimot
