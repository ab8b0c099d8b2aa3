#pragma once
/// \file
/// The whole core of agrimot (Eigen only): math, filters, assignment, tracking, perception.
/// File formats are in <agrimot/io/...> (target agrimot::io), the synthetic greenhouse in
/// <agrimot/sim/...> (agrimot::sim), adapters in <agrimot/opencv|l515|abb/...>.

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
