#pragma once
/// \file
/// Checked conversions from the numpy arrays users pass to the C++ core. Every check raises
/// agrimot.InvalidArgument (a ValueError) naming the argument, or TypeError for a dtype that numpy
/// itself would not cast safely to float64 (complex, object, str, ...), as scipy does.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <cmath>
#include <cstddef>
#include <initializer_list>
#include <string>
#include "agrimot/core/error.hpp"

namespace agrimot_python {

namespace py = pybind11;

/// A C-contiguous float64 array of Python's floats.
using Float64Array = py::array_t<double, py::array::c_style>;

/// "(3, 4)" for an array of that shape, for messages.
inline std::string shape_text(const py::array& a) {
  std::string text = "(";
  for (py::ssize_t d = 0; d < a.ndim(); ++d) {
    if (d > 0) text += ", ";
    text += std::to_string(a.shape(d));
  }
  return text + (a.ndim() == 1 ? ",)" : ")");
}

/// `obj` as a C-contiguous float64 array: no copy when it already is one, else numpy's safe cast
/// (bool, signed and unsigned integers, float16/32/64). Raises TypeError for any other dtype.
inline Float64Array as_float64(py::handle obj, const char* name) {
  py::array a = py::array::ensure(obj);
  if (!a) {
    throw py::type_error(std::string(name) + " must be an array of numbers");
  }
  const char kind = a.dtype().kind();
  const bool real = kind == 'b' || kind == 'i' || kind == 'u' || (kind == 'f' && a.itemsize() <= 8);
  if (!real) {
    throw py::type_error(std::string(name) + " must hold real numbers (bool, int or float up to " +
                         "64 bits), not dtype " + std::string(py::str(a.dtype())));
  }
  return Float64Array::ensure(a);
}

/// Checks that `a` has the given shape; -1 accepts any extent in that axis.
inline void require_shape(const py::array& a, const char* name,
                          std::initializer_list<py::ssize_t> shape) {
  bool ok = a.ndim() == static_cast<py::ssize_t>(shape.size());
  std::string expected = "(";
  py::ssize_t d = 0;
  for (const py::ssize_t extent : shape) {
    if (d > 0) expected += ", ";
    expected += extent < 0 ? std::string("N") : std::to_string(extent);
    if (ok && extent >= 0 && a.shape(d) != extent) ok = false;
    ++d;
  }
  expected += shape.size() == 1 ? ",)" : ")";
  if (!ok) {
    throw agrimot::InvalidArgument(std::string(name) + " must have shape " + expected +
                                   ", not " + shape_text(a));
  }
}

/// Checks that every entry of `a` is finite.
inline void require_finite(const Float64Array& a, const char* name) {
  const double* p = a.data();
  for (py::ssize_t i = 0; i < a.size(); ++i) {
    if (!std::isfinite(p[i])) {
      throw agrimot::InvalidArgument(std::string(name) + " holds a non-finite value (" +
                                     std::to_string(p[i]) + ")");
    }
  }
}

}  // namespace agrimot_python
