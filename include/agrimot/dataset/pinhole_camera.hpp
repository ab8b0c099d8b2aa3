#pragma once
/// \file
/// A distortion-free pinhole camera: the intrinsics a dataset carries and the simulator renders
/// with. Camera frame as in OpenCV and librealsense: x right, y down, z forward, metres.

#include <Eigen/Core>
#include <cmath>

#include "agrimot/core/error.hpp"

namespace agrimot {

/// Image size and intrinsics (pixels) of an ideal pinhole camera.
struct PinholeCamera {
  int width = 0;
  int height = 0;
  double fx = 0;  ///< focal length in pixel widths
  double fy = 0;  ///< focal length in pixel heights
  double cx = 0;  ///< principal point, column (pixel centres at integer + 0.5 from the corner)
  double cy = 0;  ///< principal point, row

  /// The L515's colour stream at 960 × 540 (about 70° × 43° field of view, as Intel lists it),
  /// the resolution of the paper's recordings (§2.2).
  static PinholeCamera l515_colour_960x540() { return {960, 540, 680.0, 680.0, 480.0, 270.0}; }

  /// Image coordinates (u = column, v = row, continuous) of a camera-frame point with z > 0.
  Eigen::Vector2d project(const Eigen::Vector3d& p) const {
    return {fx * p.x() / p.z() + cx, fy * p.y() / p.z() + cy};
  }

  /// Direction (z = 1) of the ray through image point (u, v).
  Eigen::Vector3d ray(double u, double v) const { return {(u - cx) / fx, (v - cy) / fy, 1.0}; }

  /// Throws InvalidArgument unless the size is positive and the intrinsics finite and positive.
  void check() const {
    if (width <= 0 || height <= 0) {
      throw InvalidArgument("PinholeCamera: width and height must be > 0");
    }
    for (const double f : {fx, fy}) {
      if (!(std::isfinite(f) && f > 0)) {
        throw InvalidArgument("PinholeCamera: fx, fy must be finite and > 0");
      }
    }
    if (!std::isfinite(cx) || !std::isfinite(cy)) {
      throw InvalidArgument("PinholeCamera: cx, cy must be finite");
    }
  }
};

}  // namespace agrimot
