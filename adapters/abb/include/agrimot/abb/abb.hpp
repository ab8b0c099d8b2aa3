#pragma once
/// \file
/// agrimot::abb: poses from ABB robot controllers — RAPID robtarget text, CSV flange pose logs and
/// the eye-in-hand composition into the camera pose T_rob_cam. Needs Eigen alone.

#include "agrimot/abb/hand_eye.hpp"
#include "agrimot/abb/pose.hpp"
#include "agrimot/abb/pose_log.hpp"
#include "agrimot/abb/robtarget.hpp"
