#pragma once
/// \file
/// Checked conversions from the numpy arrays users pass to the C++ core. Every check raises
/// agrimot.InvalidArgument (a ValueError) naming the argument, or TypeError for a dtype that numpy
/// itself would not cast safely to float64 (complex, object, str, ...), as scipy does.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <new>
#include <string>
#include <vector>
#include "agrimot/core/error.hpp"
#if defined(__unix__) || defined(__APPLE__)
#include <unistd.h>
#endif

namespace agrimot_python {

namespace py = pybind11;

/// A C-contiguous float64 array of Python's floats.
using Float64Array = py::array_t<double, py::array::c_style>;

/// A new C-contiguous float64 array of `shape`, uninitialised.
inline py::array_t<double> new_float64_array(std::initializer_list<py::ssize_t> shape) {
  return py::array_t<double>(std::vector<py::ssize_t>(shape));
}

/// "(3, 4)" for an array of that shape, for messages.
inline std::string shape_text(const py::array& a) {
  std::string text = "(";
  for (py::ssize_t d = 0; d < a.ndim(); ++d) {
    if (d > 0) text += ", ";
    text += std::to_string(a.shape(d));
  }
  return text + (a.ndim() == 1 ? ",)" : ")");
}

/// `obj` as a numpy array (no copy when it is one). Raises TypeError when numpy cannot make one.
inline py::array as_array(py::handle obj, const char* name) {
  py::array a = py::array::ensure(obj);
  if (!a) {
    throw py::type_error(std::string(name) + " must be an array of numbers");
  }
  return a;
}

/// Checks that `a` holds what numpy casts safely to float64 (bool, signed and unsigned integers,
/// float16/32/64); raises TypeError for any other dtype (complex, object, str, float128, ...).
inline void require_real_dtype(const py::array& a, const char* name) {
  const char kind = a.dtype().kind();
  const bool real = kind == 'b' || kind == 'i' || kind == 'u' || (kind == 'f' && a.itemsize() <= 8);
  if (!real) {
    throw py::type_error(std::string(name) + " must hold real numbers (bool, int or float up to " +
                         "64 bits), not dtype " + std::string(py::str(a.dtype())));
  }
}

/// `obj` as a C-contiguous float64 array: no copy when it already is one, else numpy's safe cast
/// (bool, signed and unsigned integers, float16/32/64). Raises TypeError for any other dtype.
inline Float64Array as_float64(py::handle obj, const char* name) {
  py::array a = as_array(obj, name);
  require_real_dtype(a, name);
  Float64Array out = Float64Array::ensure(a);
  if (!out) throw std::bad_alloc();  // the only way a real array fails to convert; MemoryError
  return out;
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
    throw agrimot::InvalidArgument(std::string(name) + " must have shape " + expected + ", not " +
                                   shape_text(a));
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

/// `obj` as a C-contiguous int64 array of whole numbers: numpy's cast of a bool or integer array,
/// or of a float array whose every value is a whole number in the range of int64 (labels and
/// counts often come as floats; they are never rounded: 1.5 raises InvalidArgument, as do NaN and
/// unsigned values above 2^63 - 1). An empty array of any dtype (numpy makes [] float64) is an
/// empty int64 array. Raises TypeError for any other dtype (complex, object, str, ...).
inline py::array_t<std::int64_t, py::array::c_style> as_int64(py::handle obj, const char* name) {
  py::array a = py::array::ensure(obj);
  if (!a) {
    throw py::type_error(std::string(name) + " must be an array of integers");
  }
  const char kind = a.dtype().kind();
  const bool integer = kind == 'b' || kind == 'i' || kind == 'u';
  if (a.size() == 0 && !integer) {
    return py::array_t<std::int64_t, py::array::c_style>(
        std::vector<py::ssize_t>(a.shape(), a.shape() + a.ndim()));
  }
  if (kind == 'f') {
    const Float64Array v = as_float64(a, name);
    constexpr double bound = 9223372036854775808.0;  // 2^63
    for (py::ssize_t i = 0; i < v.size(); ++i) {
      const double x = v.data()[i];
      if (!(x >= -bound && x < bound) || x != std::floor(x)) {
        throw agrimot::InvalidArgument(std::string(name) + " holds " + std::to_string(x) +
                                       ", not a whole number in the range of int64");
      }
    }
  } else if (!integer) {
    throw py::type_error(std::string(name) + " must hold integers (bool, int, or whole-number " +
                         "floats), not dtype " + std::string(py::str(a.dtype())));
  }
  if (kind == 'u' && a.itemsize() == 8) {
    const py::object largest = a.attr("max")();
    if (largest.cast<std::uint64_t>() > static_cast<std::uint64_t>(INT64_MAX)) {
      throw agrimot::InvalidArgument(std::string(name) + " holds a value above 2^63 - 1");
    }
  }
  // numpy does not count uint64 -> int64 or float -> int64 as safe casts; the values were checked
  // above.
  const py::array cast = a.attr("astype")("int64", py::arg("order") = "C");
  auto out = py::array_t<std::int64_t, py::array::c_style>::ensure(cast);
  if (!out) throw std::bad_alloc();
  return out;
}

/// Checks that a new array of `count` items of `itemsize` bytes would fit in the machine's
/// physical memory, and raises MemoryError (as numpy does when it cannot allocate) before trying:
/// a view claiming 2**40 elements (a stride-0 `as_strided`) is refused instead of being copied
/// into memory the system may promise but cannot give.
inline void require_allocatable(py::ssize_t count, std::size_t itemsize, const char* name) {
  const auto items = static_cast<unsigned long long>(count);
  unsigned long long limit = std::numeric_limits<unsigned long long>::max();
#if defined(__unix__) || defined(__APPLE__)
  const long pages = sysconf(_SC_PHYS_PAGES);
  const long page_size = sysconf(_SC_PAGESIZE);
  if (pages > 0 && page_size > 0) {
    limit = static_cast<unsigned long long>(pages) * static_cast<unsigned long long>(page_size);
  }
#endif
  if (items > limit / itemsize) {
    const std::string message = name + std::string(" needs a copy of ") + std::to_string(items) +
                                " items of " + std::to_string(itemsize) +
                                " bytes, more than this machine's memory (" +
                                std::to_string(limit >> 20) + " MiB)";
    PyErr_SetString(PyExc_MemoryError, message.c_str());
    throw py::error_already_set();
  }
}

/// numpy's PyArray_FromAny(obj, float64, ...): an aligned float64 array contiguous in Fortran
/// order when `fortran`, in C order otherwise. An array is cast safely (TypeError otherwise); a
/// list or other sequence is read as float64 directly, numpy's error (ValueError for a ragged
/// list or a string that is no number) propagating.
inline py::array from_any_as_float64(py::handle obj, bool fortran) {
  using api = py::detail::npy_api;
  const int order = fortran ? api::NPY_ARRAY_F_CONTIGUOUS_ : api::NPY_ARRAY_C_CONTIGUOUS_;
  // PyArray_FromAny takes over the reference to the dtype.
  PyObject* a = api::get().PyArray_FromAny_(
      obj.ptr(), py::dtype::of<double>().release().ptr(), 0, 0,
      api::NPY_ARRAY_ENSUREARRAY_ | api::NPY_ARRAY_ALIGNED_ | order, nullptr);
  if (a == nullptr) throw py::error_already_set();
  return py::reinterpret_steal<py::array>(a);
}

/// `obj` as a float64 array stored contiguously in C or in Fortran order: no copy when it already
/// is either, else a copy in Fortran order when `fortran`, in C order otherwise (numpy's safe cast,
/// as as_float64). A list is read by numpy as float64 directly, as scipy reads its inputs, so that
/// Python ints beyond int64 are taken too. Raises TypeError for other dtypes, MemoryError for a
/// copy beyond memory.
inline py::array as_float64_contiguous(py::handle obj, const char* name, bool fortran) {
  if (!py::isinstance<py::array>(obj)) return from_any_as_float64(obj, false);
  const auto a = py::reinterpret_borrow<py::array>(obj);
  require_real_dtype(a, name);
  const bool aligned = (a.flags() & py::detail::npy_api::NPY_ARRAY_ALIGNED_) != 0;
  if (aligned && (py::array_t<double, py::array::c_style>::check_(a) ||
                  py::array_t<double, py::array::f_style>::check_(a))) {
    return a;
  }
  require_allocatable(a.size(), sizeof(double), name);
  return from_any_as_float64(a, fortran);
}

}  // namespace agrimot_python
