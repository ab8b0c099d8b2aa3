#pragma once
/// \file
/// The parts of the `agrimot._agrimot` extension: each binds one layer of the library into the
/// module, and module.cpp calls them in order.
#include <pybind11/pybind11.h>

namespace agrimot_python {

/// agrimot.Error and its subclasses, and the translation of every agrimot::Error into them.
void bind_errors(pybind11::module_& m);

/// agrimot.linear_sum_assignment (scipy's drop-in) and agrimot.sparse_assignment.
void bind_assignment(pybind11::module_& m);

/// agrimot.Tracker (the double-precision constant-position 3D tracker) with agrimot.FrameResult
/// and agrimot.TrackArrays, its results as numpy arrays.
void bind_tracker(pybind11::module_& m);

}  // namespace agrimot_python
