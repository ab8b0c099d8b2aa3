#pragma once
/// \file
/// The camera's pose in the robot base frame, T_rob_cam, from the flange pose the controller
/// reports and the eye-in-hand calibration (paper §2.1): T_rob_cam = T_rob_flange · T_flange_cam.
/// It carries camera-frame points and detections into the robot frame: p_rob = T_rob_cam · p_cam.

#include <vector>

#include <Eigen/Geometry>

#include "agrimot/abb/pose.hpp"
#include "agrimot/abb/pose_log.hpp"

namespace agrimot::abb {

/// T_rob_cam from T_rob_flange (the robtarget of tool0 in wobj0) and T_flange_cam (the camera's
/// pose in the flange frame, which eye-in-hand calibration estimates; OpenCV's
/// calibrateHandEye returns it as R_cam2gripper, t_cam2gripper). Throws InvalidArgument when
/// either is not a finite rigid transform.
inline Eigen::Isometry3d camera_pose(const Eigen::Isometry3d& T_rob_flange,
                                     const Eigen::Isometry3d& T_flange_cam) {
  require_rigid(T_rob_flange, "camera_pose: T_rob_flange");
  require_rigid(T_flange_cam, "camera_pose: T_flange_cam");
  return T_rob_flange * T_flange_cam;
}

/// camera_pose for every entry of a flange pose log, stamps kept.
inline std::vector<StampedPose> camera_poses(const std::vector<StampedPose>& flange_log,
                                             const Eigen::Isometry3d& T_flange_cam) {
  std::vector<StampedPose> out;
  out.reserve(flange_log.size());
  for (const auto& entry : flange_log) {
    out.push_back({entry.stamp, camera_pose(entry.pose, T_flange_cam)});
  }
  return out;
}

}  // namespace agrimot::abb
