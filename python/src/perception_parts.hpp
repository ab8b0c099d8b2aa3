#pragma once
/// \file
/// The pieces of bind_perception, one file each.
#include <pybind11/pybind11.h>

namespace agrimot_python {

namespace py = pybind11;

/// agrimot.PinholeCamera and agrimot.depth_to_cloud (camera.cpp).
void bind_camera(py::module_& m);

/// agrimot.fit_sphere and agrimot.SphereFit (sphere_fit.cpp).
void bind_fit_sphere(py::module_& m);

/// agrimot.lift, agrimot.LiftResult and agrimot.lift_config (lift.cpp).
void bind_lift(py::module_& m);

}  // namespace agrimot_python
