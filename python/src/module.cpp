// The `agrimot._agrimot` extension module; the package python/agrimot/ re-exports it.
#include <pybind11/pybind11.h>
#include "agrimot/version.hpp"
#include "bindings.hpp"

PYBIND11_MODULE(_agrimot, m) {
  m.doc() = "agrimot's C++ core: assignment, tracking, perception and evaluation.";
  m.attr("__version__") = AGRIMOT_VERSION_STRING;
  agrimot_python::bind_errors(m);
  agrimot_python::bind_assignment(m);
  agrimot_python::bind_tracker(m);
  agrimot_python::bind_perception(m);
  agrimot_python::bind_metrics(m);
  agrimot_python::bind_simulation(m);
}
