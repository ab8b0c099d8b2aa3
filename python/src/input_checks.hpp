#pragma once
/// \file
/// Size and value checks shared by the conversions of lift's inputs.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <algorithm>
#include <cstddef>
#include <limits>
#include <string>
#include "agrimot/core/error.hpp"
#include "agrimot/io/limits.hpp"

namespace agrimot_python {

namespace py = pybind11;

/// Raises InvalidArgument when an image of `pixels` pixels is beyond the readers' limit.
inline void require_image_size(std::size_t pixels, const std::string& name) {
  if (pixels > agrimot::io::Limits::max_image_pixels) {
    throw agrimot::InvalidArgument(name + ": " + std::to_string(pixels) +
                                   " pixels exceed the limit of " +
                                   std::to_string(agrimot::io::Limits::max_image_pixels) +
                                   " (agrimot::io::Limits::max_image_pixels)");
  }
}

/// a · b, or the largest size_t when it overflows: above every limit.
inline std::size_t product(std::size_t a, std::size_t b) {
  return b != 0 && a > std::numeric_limits<std::size_t>::max() / b
             ? std::numeric_limits<std::size_t>::max()
             : a * b;
}

/// The product of a's first `axes` extents (all when -1), or the largest size_t when it
/// overflows: above every limit.
inline std::size_t element_count(const py::array& a, py::ssize_t axes = -1) {
  const py::ssize_t n_axes = axes < 0 ? a.ndim() : std::min(axes, a.ndim());
  std::size_t n = 1;
  for (py::ssize_t d = 0; d < n_axes; ++d) {
    const auto extent = static_cast<std::size_t>(a.shape(d));
    if (extent != 0 && n > std::numeric_limits<std::size_t>::max() / extent) {
      return std::numeric_limits<std::size_t>::max();
    }
    n *= extent;
  }
  return n;
}

/// A non-negative int of `obj` (a Python or numpy integer), else InvalidArgument naming `name`.
inline int non_negative_int(py::handle obj, const std::string& name) {
  if (py::isinstance<py::str>(obj) || py::isinstance<py::bytes>(obj)) {
    throw agrimot::InvalidArgument(name + " must be an integer");
  }
  PyObject* index = PyNumber_Index(obj.ptr());
  if (index == nullptr) {
    PyErr_Clear();
    throw agrimot::InvalidArgument(name + " must be an integer");
  }
  const long long v = PyLong_AsLongLong(index);
  Py_DECREF(index);
  if (v == -1 && PyErr_Occurred()) {
    PyErr_Clear();
    throw agrimot::InvalidArgument(name + " is out of range");
  }
  if (v < 0 || v > std::numeric_limits<int>::max()) {
    throw agrimot::InvalidArgument(name + " must be >= 0 and fit an int, got " + std::to_string(v));
  }
  return static_cast<int>(v);
}

}  // namespace agrimot_python
