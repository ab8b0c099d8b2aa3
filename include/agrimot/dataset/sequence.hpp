#pragma once
/// \file
/// A recorded (or simulated) sequence: one plant seen along the camera path, frame by frame.

#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "agrimot/dataset/pinhole_camera.hpp"

namespace agrimot {

/// What is known of one frame before looking at its data: when, at which height step of the path
/// and from where the camera saw the scene.
struct SequenceFrame {
  std::int64_t index = 0;  ///< 1, 2, ...: the MOTChallenge frame number
  double stamp = 0;        ///< seconds, non-decreasing
  int height_step = 1;     ///< 1, 2, ...: the level of the path (§2.2), non-decreasing
  Eigen::Isometry3d T_rob_cam = Eigen::Isometry3d::Identity();  ///< camera → robot base
};

/// One sequence (plant): its camera and frames.
struct Sequence {
  std::string name;
  PinholeCamera camera;
  std::vector<SequenceFrame> frames;
};

}  // namespace agrimot
