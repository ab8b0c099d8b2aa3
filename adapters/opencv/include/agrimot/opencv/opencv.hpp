#pragma once
/// \file
/// agrimot::opencv: cv::Mat in and out of agrimot's types — organized clouds without copying,
/// masks, 16-bit depth images — and an algebraic sphere fit through cv::solve. Needs OpenCV's
/// core and imgcodecs modules.

#include "agrimot/opencv/cloud_mat.hpp"
#include "agrimot/opencv/depth_mat.hpp"
#include "agrimot/opencv/mask_mat.hpp"
#include "agrimot/opencv/sphere_fit.hpp"
