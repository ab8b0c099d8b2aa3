// What a ```c++ fragment of README.md or docs/*.md may use without declaring it. Each fragment is
// compiled (not run) as the body of a function after this prelude; its #include lines are moved
// before the function. The names below are declared, never defined: a fragment is checked by the
// compiler, not executed.
#pragma once

#include <vector>

#include <Eigen/Geometry>

#include <agrimot/agrimot.hpp>
#include <agrimot/perception.hpp>

namespace agrimot_docs {

/// A tracker with its world model, as in docs/tracking.md.
extern agrimot::Tracker3d tracker;
/// One frame's 3D detections and its stamp, in seconds.
extern std::vector<agrimot::Detection3d> detections;
extern double stamp;
/// One image's 2D detections (box, mask, score, class per tomato), as in docs/adapters.md.
extern std::vector<agrimot::Detection2d> detections2d;
/// The eye-in-hand calibration: the camera's pose in the flange frame.
extern Eigen::Isometry3d T_flange_cam;

}  // namespace agrimot_docs
