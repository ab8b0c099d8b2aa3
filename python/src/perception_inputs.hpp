#pragma once
/// \file
/// The numpy (and COCO RLE) inputs of agrimot.lift and agrimot.depth_to_cloud turned into the
/// library's types, every shape, dtype, size and value checked first.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <Eigen/Geometry>
#include <vector>
#include "agrimot/dataset/pinhole_camera.hpp"
#include "agrimot/perception/detection2d.hpp"

namespace agrimot_python {

namespace py = pybind11;

/// An organized cloud as lift reads it: a C-contiguous (H, W, 3) float32 or float64 array, held
/// alive by `array` (float32 and float64 input is used as it is, when already C-contiguous).
struct CloudInput {
  py::array array;
  bool single = false;  ///< float32 (else float64)
  int height = 0;
  int width = 0;
};

/// `cloud` ((H, W, 3), any real dtype; NaN or z <= 0 = no point) checked and converted. Raises
/// InvalidArgument for another shape or more than agrimot::io::Limits::max_image_pixels points,
/// TypeError for a dtype that is not real.
CloudInput cloud_input(py::handle cloud);

/// The intrinsics `camera` names for an image of `height` x `width` pixels: an
/// agrimot.PinholeCamera of that size, a mapping with fx, fy, cx, cy (and optionally width and
/// height, which must match), or a sequence (fx, fy, cx, cy). Raises InvalidArgument when its size
/// differs from the image's or its values are not valid (PinholeCamera::check).
agrimot::PinholeCamera camera_from(py::handle camera, int height, int width);

/// The organized cloud (H, W, 3) float64 of a depth image (H, W) of camera-frame z values times
/// `depth_scale` (metres): pixel (row, col) is z · ((col + 0.5 − cx) / fx, (row + 0.5 − cy) / fy,
/// 1), the pixel centre's ray of agrimot::PinholeCamera; a depth that is not finite and > 0 gives
/// NaN (no point).
py::array_t<double> depth_to_cloud(py::handle depth, py::handle camera, double depth_scale);

/// The masks of `masks`: a (K, H, W) bool or integer array (non-zero = inside), or a list whose
/// items are (H, W) arrays or COCO RLE dicts {"size": [h, w], "counts": str | bytes | list of int}.
/// Each mask is stored cropped to the box of its true pixels. Raises TypeError for a float or
/// other dtype, InvalidArgument for a wrong shape, more than agrimot::io::Limits::max_mask_pixels
/// pixels in all, a malformed dict or count list, ParseError for a malformed counts string.
std::vector<agrimot::Mask> masks_from(py::handle masks);

/// The detections of one frame: `masks` (see masks_from) with `boxes` ((K, 4) x, y, w, h pixels;
/// None: each mask's tight box), `scores` ((K,); None: 1) and `labels` ((K,) integers; None: 0).
/// Raises InvalidArgument when the K differ or a value is not finite (scores, boxes) or does not
/// fit a C int (labels).
std::vector<agrimot::Detection2d> detections_from(py::handle masks, py::handle boxes,
                                                  py::handle scores, py::handle labels);

/// The camera-to-robot transform of a (4, 4) array. Raises InvalidArgument unless it is finite,
/// its last row is (0, 0, 0, 1) to 1e-9 and its rotation orthonormal and right-handed to 1e-6.
Eigen::Isometry3d pose_from(py::handle pose, const char* name);

/// A (4, 4) float64 array of a transform.
py::array_t<double> pose_array(const Eigen::Isometry3d& T);

}  // namespace agrimot_python
