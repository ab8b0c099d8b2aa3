#pragma once
/// \file
/// The whole core of agrimot (Eigen only): math, filters, assignment, tracking, perception, the
/// dataset value types and evaluation. The experiment pipeline (<agrimot/experiment/...>) runs
/// plants on threads and is included on its own.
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

#include "agrimot/perception/coco_rle.hpp"
#include "agrimot/perception/detection2d.hpp"
#include "agrimot/perception/lift.hpp"
#include "agrimot/perception/mask.hpp"
#include "agrimot/perception/point_cloud.hpp"
#include "agrimot/perception/roi.hpp"
#include "agrimot/perception/sensor_model.hpp"
#include "agrimot/perception/sphere_fit.hpp"

#include "agrimot/dataset/frame_record.hpp"
#include "agrimot/dataset/pinhole_camera.hpp"
#include "agrimot/dataset/sequence.hpp"
#include "agrimot/dataset/sequence_source.hpp"

#include "agrimot/eval/camera_counts.hpp"
#include "agrimot/eval/counting.hpp"
#include "agrimot/eval/detection_counts.hpp"
#include "agrimot/eval/height_steps.hpp"
#include "agrimot/eval/mot_metrics.hpp"
