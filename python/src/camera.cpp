// agrimot.PinholeCamera and agrimot.depth_to_cloud: the intrinsics of a depth image and its
// organized cloud.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cmath>
#include <string>

#include "agrimot/core/error.hpp"
#include "agrimot/dataset/pinhole_camera.hpp"
#include "agrimot/io/limits.hpp"
#include "perception_inputs.hpp"
#include "perception_parts.hpp"

namespace agrimot_python {
namespace {

using agrimot::InvalidArgument;

/// "PinholeCamera(width=..., ...)", every value as Python writes it.
std::string camera_repr(const agrimot::PinholeCamera& c) {
  return "PinholeCamera(width=" + std::to_string(c.width) + ", height=" + std::to_string(c.height) +
         ", fx=" + std::string(py::repr(py::float_(c.fx))) +
         ", fy=" + std::string(py::repr(py::float_(c.fy))) +
         ", cx=" + std::string(py::repr(py::float_(c.cx))) +
         ", cy=" + std::string(py::repr(py::float_(c.cy))) + ")";
}

/// A checked camera (PinholeCamera::check).
agrimot::PinholeCamera make_camera(int width, int height, double fx, double fy, double cx,
                                   double cy) {
  agrimot::PinholeCamera c{width, height, fx, fy, cx, cy};
  c.check();
  return c;
}

}  // namespace

void bind_camera(py::module_& m) {
  using agrimot::PinholeCamera;
  py::class_<PinholeCamera>(m, "PinholeCamera", R"doc(
An ideal pinhole camera: image size and intrinsics in pixels, no distortion.

Camera frame as in OpenCV and librealsense: x right, y down, z forward, metres. The pixel at
(row, col) covers [col, col + 1) x [row, row + 1) in continuous image coordinates, so its centre
is (col + 0.5, row + 0.5) and its ray is ((col + 0.5 - cx) / fx, (row + 0.5 - cy) / fy, 1). For
intrinsics that put pixel centres at integers (OpenCV's calibration, librealsense's ppx, ppy),
add 0.5 to cx and cy.

Parameters
----------
width, height : int
    Image size in pixels, > 0.
fx, fy : float
    Focal lengths in pixel widths and heights, finite and > 0.
cx, cy : float
    Principal point (column, row), finite.

Raises
------
agrimot.InvalidArgument
    When a value is out of its domain.
)doc")
      .def(py::init(&make_camera), py::arg("width"), py::arg("height"), py::arg("fx"),
           py::arg("fy"), py::arg("cx"), py::arg("cy"))
      .def_readonly("width", &PinholeCamera::width, "Image width in pixels.")
      .def_readonly("height", &PinholeCamera::height, "Image height in pixels.")
      .def_readonly("fx", &PinholeCamera::fx, "Focal length in pixel widths.")
      .def_readonly("fy", &PinholeCamera::fy, "Focal length in pixel heights.")
      .def_readonly("cx", &PinholeCamera::cx, "Principal point, column.")
      .def_readonly("cy", &PinholeCamera::cy, "Principal point, row.")
      .def_static("l515_colour_960x540", &PinholeCamera::l515_colour_960x540,
                  "The L515's colour camera at 960 x 540 pixels (fx = fy = 680), the resolution "
                  "of the paper's recordings and of agrimot.simulate_plant.")
      .def(
          "scaled",
          [](const PinholeCamera& c, double factor) {
            if (!(factor > 0) || !std::isfinite(factor)) {
              throw InvalidArgument("scaled: factor must be finite and > 0");
            }
            const double w = std::round(c.width * factor);
            const double h = std::round(c.height * factor);
            if (w < 1 || h < 1 || w * h > double(agrimot::io::Limits::max_image_pixels)) {
              throw InvalidArgument("scaled: the scaled image must have 1 to " +
                                    std::to_string(agrimot::io::Limits::max_image_pixels) +
                                    " pixels");
            }
            return make_camera(static_cast<int>(w), static_cast<int>(h), c.fx * factor,
                               c.fy * factor, c.cx * factor, c.cy * factor);
          },
          py::arg("factor"), R"doc(
The same camera with an image `factor` times as wide and high (sizes rounded).

Parameters
----------
factor : float
    Scale of the image, > 0; focal lengths and principal point scale with it.

Returns
-------
PinholeCamera

Raises
------
agrimot.InvalidArgument
    For a factor that is not finite and > 0, or an image of no pixel or too many.
)doc")
      .def("__repr__", &camera_repr)
      .def("__eq__",
           [](const PinholeCamera& a, const PinholeCamera& b) {
             return a.width == b.width && a.height == b.height && a.fx == b.fx && a.fy == b.fy &&
                    a.cx == b.cx && a.cy == b.cy;
           })
      .def(py::pickle(
          [](const PinholeCamera& c) {
            return py::make_tuple(c.width, c.height, c.fx, c.fy, c.cx, c.cy);
          },
          [](const py::tuple& t) {
            if (py::len(t) != 6) throw InvalidArgument("PinholeCamera: bad pickled state");
            return make_camera(t[0].cast<int>(), t[1].cast<int>(), t[2].cast<double>(),
                               t[3].cast<double>(), t[4].cast<double>(), t[5].cast<double>());
          }));
  m.def(
      "depth_to_cloud",
      [](const py::object& depth, const py::object& camera, double depth_scale) {
        return depth_to_cloud(depth, camera, depth_scale);
      },
      py::arg("depth"), py::arg("camera"), py::kw_only(), py::arg("depth_scale") = 1.0, R"doc(
The organized point cloud of a depth image.

Pixel (row, col) with depth d (the camera-frame z of what it sees, d = depth * depth_scale
metres) becomes the point d * ((col + 0.5 - cx) / fx, (row + 0.5 - cy) / fy, 1) (see
PinholeCamera for the pixel-centre convention). A depth that is not finite and > 0 (0 is how
depth cameras say "no return") becomes a NaN point. Releases the GIL while it computes.

Parameters
----------
depth : array_like, shape (H, W)
    Depths of any real dtype (uint16 with depth_scale=0.001 for millimetres, say).
camera : PinholeCamera or mapping or sequence
    The intrinsics: a PinholeCamera of size W x H, a mapping with fx, fy, cx, cy (width and
    height optional), or a sequence (fx, fy, cx, cy).
depth_scale : float, optional
    Metres per depth unit, finite and > 0 (default 1: depth in metres).

Returns
-------
numpy.ndarray, shape (H, W, 3), float64
    The camera-frame points in metres, NaN where there is no depth.

Raises
------
agrimot.InvalidArgument
    For a wrong shape, an image beyond 2**26 pixels, intrinsics of another size or invalid ones.
TypeError
    For a dtype that is not real, or a camera of another type.
)doc");
}

}  // namespace agrimot_python
