#pragma once
/// \file
/// The data of one frame: organized cloud, 2D detections and, where known, the ground truth.

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "agrimot/core/box.hpp"
#include "agrimot/perception/detection2d.hpp"
#include "agrimot/perception/point_cloud.hpp"

namespace agrimot {

/// One labelled object in a frame: its image box and track id (what MOT ground truth holds) and,
/// where known (always in simulation), its 3D centre in the robot frame and radius, metres.
struct TruthObject {
  int id = 0;
  Boxd box;
  std::optional<Eigen::Vector3d> center;
  std::optional<double> radius;
};

/// Everything a frame holds besides its SequenceFrame: the organized cloud registered to the colour
/// image (camera frame, NaN = no return), the detector's output and the labels.
struct FrameRecord {
  PointCloud<float> cloud;
  std::vector<Detection2d> detections;
  std::vector<TruthObject> truth;
};

}  // namespace agrimot
