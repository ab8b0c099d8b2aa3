// agrimot's perception layer in Python: the camera and depth images, sphere fitting, and lift.
#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "perception_parts.hpp"

namespace agrimot_python {

void bind_perception(py::module_& m) {
  bind_camera(m);
  bind_fit_sphere(m);
  bind_lift(m);
}

}  // namespace agrimot_python
