#pragma once
/// \file
/// The camera step's rejected-detection (RD) and non-valid-sphere-fit (NSF) percentages (paper,
/// §2.5 and Table 2).

#include <algorithm>
#include <cstdint>

namespace agrimot {

/// What became of the 2D detections of some frames in the camera step (paper, Table 2).
struct CameraCounts {
  std::int64_t detections = 0;   ///< 2D detections handed to the 3D step
  std::int64_t rejected = 0;     ///< no 3D points under the mask (RD)
  std::int64_t invalid_fit = 0;  ///< a sphere fit with non-valid centre or radius (NSF)

  /// RD: rejected detections, percent of all detections (0 when there are none).
  double rd() const { return percent(rejected); }
  /// NSF: detections with a non-valid sphere fit, percent of all detections (0 when none).
  double nsf() const { return percent(invalid_fit); }

  CameraCounts& operator+=(const CameraCounts& o) {
    detections += o.detections;
    rejected += o.rejected;
    invalid_fit += o.invalid_fit;
    return *this;
  }

 private:
  double percent(std::int64_t n) const {
    return 100.0 * static_cast<double>(n) / std::max(1.0, static_cast<double>(detections));
  }
};

}  // namespace agrimot
