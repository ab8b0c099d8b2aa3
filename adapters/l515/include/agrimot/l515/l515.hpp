#pragma once
/// \file
/// agrimot::l515: the Intel RealSense camera model without librealsense — intrinsics (from JSON or
/// rs2_intrinsics), deprojection as the SDK computes it, depth images as organized clouds.

#include "agrimot/l515/deproject.hpp"
#include "agrimot/l515/intrinsics.hpp"
#include "agrimot/l515/intrinsics_json.hpp"
