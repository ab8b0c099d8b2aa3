// lift's numpy inputs as the library's clouds, detections and poses.
#include "perception_inputs.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <new>
#include <string>
#include <utility>
#include <vector>

#include "agrimot/core/error.hpp"
#include "agrimot/io/limits.hpp"
#include "agrimot/perception/lift.hpp"
#include "arrays.hpp"
#include "input_checks.hpp"

namespace agrimot_python {

using agrimot::InvalidArgument;

CloudInput cloud_input(py::handle cloud) {
  py::array a = py::array::ensure(cloud);
  if (!a) throw py::type_error("cloud must be an array of numbers");
  require_shape(a, "cloud", {-1, -1, 3});
  require_image_size(element_count(a, 2), "cloud");
  CloudInput in;
  in.height = static_cast<int>(a.shape(0));
  in.width = static_cast<int>(a.shape(1));
  if (a.dtype().kind() == 'f' && a.itemsize() == 4) {
    in.single = true;
    in.array = py::array_t<float, py::array::c_style>::ensure(a);
    if (!in.array) throw std::bad_alloc();
  } else {
    in.array = as_float64(a, "cloud");
  }
  return in;
}

agrimot::PinholeCamera camera_from(py::handle camera, int height, int width) {
  agrimot::PinholeCamera c;
  const auto size_error = [&](int w, int h) {
    return InvalidArgument("camera: its image is " + std::to_string(w) + " x " + std::to_string(h) +
                           " pixels, the depth image's " + std::to_string(width) + " x " +
                           std::to_string(height));
  };
  const auto number = [](py::handle v, const char* what) {
    if (py::isinstance<py::str>(v) || py::isinstance<py::bytes>(v)) {
      throw py::type_error(std::string("camera ") + what + " must be a number");
    }
    return py::float_(py::reinterpret_borrow<py::object>(v)).cast<double>();
  };
  if (py::isinstance<agrimot::PinholeCamera>(camera)) {
    c = camera.cast<agrimot::PinholeCamera>();
    if (c.width != width || c.height != height) throw size_error(c.width, c.height);
  } else if (py::isinstance<py::dict>(camera)) {
    const py::dict d = py::reinterpret_borrow<py::dict>(camera);
    for (const char* key : {"fx", "fy", "cx", "cy"}) {
      if (!d.contains(key)) {
        throw InvalidArgument(std::string("camera: the mapping has no '") + key + "'");
      }
    }
    c.fx = number(d["fx"], "fx");
    c.fy = number(d["fy"], "fy");
    c.cx = number(d["cx"], "cx");
    c.cy = number(d["cy"], "cy");
    const int w = d.contains("width") ? non_negative_int(d["width"], "camera width") : width;
    const int h = d.contains("height") ? non_negative_int(d["height"], "camera height") : height;
    if (w != width || h != height) throw size_error(w, h);
  } else if (py::isinstance<py::sequence>(camera) && !py::isinstance<py::str>(camera)) {
    const py::sequence s = py::reinterpret_borrow<py::sequence>(camera);
    if (py::len(s) != 4) {
      throw InvalidArgument("camera: a sequence must be (fx, fy, cx, cy), not " +
                            std::to_string(py::len(s)) + " values");
    }
    c.fx = number(s[0], "fx");
    c.fy = number(s[1], "fy");
    c.cx = number(s[2], "cx");
    c.cy = number(s[3], "cy");
  } else {
    throw py::type_error(
        "camera must be an agrimot.PinholeCamera, a mapping with fx, fy, cx, cy or a sequence "
        "(fx, fy, cx, cy)");
  }
  c.width = width;
  c.height = height;
  c.check();
  return c;
}

py::array_t<double> depth_to_cloud(py::handle depth, py::handle camera, double depth_scale) {
  py::array a = py::array::ensure(depth);
  if (!a) throw py::type_error("depth must be an array of numbers");
  require_shape(a, "depth", {-1, -1});
  require_image_size(element_count(a), "depth");
  if (!(depth_scale > 0) || !std::isfinite(depth_scale)) {
    throw InvalidArgument("depth_scale must be finite and > 0");
  }
  const int height = static_cast<int>(a.shape(0));
  const int width = static_cast<int>(a.shape(1));
  const agrimot::PinholeCamera c = camera_from(camera, height, width);
  const Float64Array z = as_float64(a, "depth");
  py::array_t<double> cloud({static_cast<py::ssize_t>(height), static_cast<py::ssize_t>(width),
                             static_cast<py::ssize_t>(3)});
  const double* in = z.data();
  double* out = cloud.mutable_data();
  {
    py::gil_scoped_release release;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (int row = 0; row < height; ++row) {
      const double y = (row + 0.5 - c.cy) / c.fy;
      for (int col = 0; col < width; ++col, ++in, out += 3) {
        const double d = *in * depth_scale;
        if (!(d > 0) || !std::isfinite(d)) {
          out[0] = out[1] = out[2] = nan;
          continue;
        }
        out[0] = d * ((col + 0.5 - c.cx) / c.fx);
        out[1] = d * y;
        out[2] = d;
      }
    }
  }
  return cloud;
}

std::vector<agrimot::Detection2d> detections_from(py::handle masks, py::handle boxes,
                                                  py::handle scores, py::handle labels) {
  std::vector<agrimot::Mask> m = masks_from(masks);
  const auto k = static_cast<py::ssize_t>(m.size());
  const auto count_error = [&](const char* name, const py::array& a) {
    return InvalidArgument(std::string(name) + " has shape " + shape_text(a) + " but there are " +
                           std::to_string(k) + " masks");
  };
  std::vector<agrimot::Detection2d> out(m.size());
  if (!boxes.is_none()) {
    py::array a = py::array::ensure(boxes);
    if (!a) throw py::type_error("boxes must be an array of numbers");
    require_shape(a, "boxes", {-1, 4});
    if (a.shape(0) != k) throw count_error("boxes", a);
    const Float64Array b = as_float64(a, "boxes");
    require_finite(b, "boxes");
    for (py::ssize_t j = 0; j < k; ++j) {
      out[static_cast<std::size_t>(j)].box = {b.at(j, 0), b.at(j, 1), b.at(j, 2), b.at(j, 3)};
    }
  } else {
    for (std::size_t j = 0; j < m.size(); ++j) {
      const agrimot::Box<int>& r = m[j].region();
      out[j].box = {static_cast<double>(r.x), static_cast<double>(r.y), static_cast<double>(r.w),
                    static_cast<double>(r.h)};
    }
  }
  if (!scores.is_none()) {
    py::array a = py::array::ensure(scores);
    if (!a) throw py::type_error("scores must be an array of numbers");
    require_shape(a, "scores", {-1});
    if (a.shape(0) != k) throw count_error("scores", a);
    const Float64Array s = as_float64(a, "scores");
    require_finite(s, "scores");
    for (py::ssize_t j = 0; j < k; ++j) out[static_cast<std::size_t>(j)].score = s.at(j);
  }
  if (!labels.is_none()) {
    py::array a = py::array::ensure(labels);
    if (!a) throw py::type_error("labels must be an array of integers");
    require_shape(a, "labels", {-1});
    if (a.shape(0) != k) throw count_error("labels", a);
    const auto l = as_int64(a, "labels");
    for (py::ssize_t j = 0; j < k; ++j) {
      const std::int64_t v = l.at(j);
      if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max()) {
        throw InvalidArgument("labels[" + std::to_string(j) + "] = " + std::to_string(v) +
                              " does not fit a 32-bit int");
      }
      out[static_cast<std::size_t>(j)].label = static_cast<int>(v);
    }
  }
  for (std::size_t j = 0; j < m.size(); ++j) out[j].mask = std::move(m[j]);
  return out;
}

Eigen::Isometry3d pose_from(py::handle pose, const char* name) {
  py::array a = py::array::ensure(pose);
  if (!a) throw py::type_error(std::string(name) + " must be a (4, 4) array");
  require_shape(a, name, {4, 4});
  const Float64Array p = as_float64(a, name);
  require_finite(p, name);
  Eigen::Matrix4d m;
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) m(r, c) = p.at(r, c);
  }
  const Eigen::RowVector4d last(0, 0, 0, 1);
  if ((m.row(3) - last).cwiseAbs().maxCoeff() > 1e-9) {
    throw InvalidArgument(std::string(name) + ": the last row must be (0, 0, 0, 1)");
  }
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = m.topLeftCorner<3, 3>();
  T.translation() = m.topRightCorner<3, 1>();
  agrimot::detail::check_pose(T);
  return T;
}

py::array_t<double> pose_array(const Eigen::Isometry3d& T) {
  py::array_t<double> out({4, 4});
  auto o = out.mutable_unchecked<2>();
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) o(r, c) = T.matrix()(r, c);
  }
  return out;
}

}  // namespace agrimot_python
