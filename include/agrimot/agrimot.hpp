#pragma once
/// \file
/// The tracker and what it is built from (Eigen only): math, motion models and the Kalman filter,
/// the assignment solver, tracks and the Tracker. This is what a robot's world model needs, and
/// all that including it costs.
///
/// The heavier parts of the core have umbrella headers of their own: <agrimot/perception.hpp>
/// (Algorithm 1: masked points to 3D detections, sphere fits, the dataset value types) and
/// <agrimot/eval.hpp> (counting, detection and MOT metrics). The components have their own
/// targets and include roots: file formats in <agrimot/io/...> (agrimot::io), the synthetic
/// greenhouse in <agrimot/sim/...> (agrimot::sim), the sensor and robot adapters in
/// <agrimot/opencv|l515|abb/...>. docs/architecture.md maps them.

#include "agrimot/version.hpp"

#include "agrimot/core/box.hpp"
#include "agrimot/core/chi2.hpp"
#include "agrimot/core/error.hpp"
#include "agrimot/core/gaussian.hpp"
#include "agrimot/core/rigid_transform.hpp"
#include "agrimot/core/validation.hpp"

#include "agrimot/filter/constant_position.hpp"
#include "agrimot/filter/constant_velocity.hpp"
#include "agrimot/filter/kalman.hpp"

#include "agrimot/assign/solve_assignment.hpp"

#include "agrimot/track/detection.hpp"
#include "agrimot/track/frame_result.hpp"
#include "agrimot/track/track.hpp"
#include "agrimot/track/tracker.hpp"
#include "agrimot/track/tracker_config.hpp"
