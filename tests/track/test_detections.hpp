#pragma once
// Detections built for tracker tests.

#include <agrimot/track/detection.hpp>

namespace agrimot::test {

/// A detection at (x, y, z) with isotropic variance `var` (m²) and the given label.
inline Detection3d detection_at(double x, double y, double z, double var, int label = 0) {
  Detection3d d;
  d.position = Gaussian3d{Eigen::Vector3d(x, y, z), var * Eigen::Matrix3d::Identity()};
  d.label = label;
  d.box = {10, 20, 30, 40};
  d.score = 0.9;
  return d;
}

}  // namespace agrimot::test
