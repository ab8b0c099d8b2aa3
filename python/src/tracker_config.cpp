// agrimot.Tracker's settings: presets, keyword overrides checked for their type here and for
// their values by the tracker (agrimot::detail::check_config), and the settings as a dict.
#include "tracker_config.hpp"

#include <Python.h>
#include <pybind11/pybind11.h>
#include <cstddef>
#include <limits>
#include <string>
#include "agrimot/core/error.hpp"
#include "agrimot/track/cost_model.hpp"
#include "agrimot/track/gate_policy.hpp"

namespace py = pybind11;

namespace agrimot_python {
namespace {

using agrimot::TrackerConfig;

/// A preset's name and the function that makes it.
struct Preset {
  const char* name;
  TrackerConfig (*make)();
};

constexpr Preset presets[] = {
    {"paper", &TrackerConfig::paper},
    {"recommended", &TrackerConfig::recommended},
};

/// The fields an override may name, in the order of TrackerConfig.
constexpr const char* field_names =
    "cost, gate_policy, gate, n_init, max_misses, process_noise, covariance_floor, "
    "recovery_gate, spatial_index, index_cell, max_pairs_per_frame";

/// The name of the type of `value`, for messages.
std::string type_name(py::handle value) {
  return py::str(reinterpret_cast<PyObject*>(Py_TYPE(value.ptr()))).cast<std::string>();
}

[[noreturn]] void wrong_type(const std::string& field, const char* expected, py::handle value) {
  throw py::type_error("Tracker: " + field + " must be " + expected + ", not " + type_name(value));
}

/// Whether `value` is a bool, Python's or numpy's: not accepted where a number is meant.
bool is_boolean(py::handle value) {
  if (PyBool_Check(value.ptr())) return true;
  static const py::handle numpy_bool =
      py::object(py::module_::import("numpy").attr("bool_")).release();
  return py::isinstance(value, numpy_bool);
}

/// A real number: Python's int and float, numpy's integer and float scalars (not bool, not str).
double real_value(py::handle value, const std::string& field) {
  if (is_boolean(value) || PyUnicode_Check(value.ptr()) || PyBytes_Check(value.ptr()) ||
      !(PyFloat_Check(value.ptr()) || PyIndex_Check(value.ptr()) ||
        py::hasattr(value, "__float__"))) {
    wrong_type(field, "a real number", value);
  }
  const double v = PyFloat_AsDouble(value.ptr());
  if (v == -1.0 && PyErr_Occurred() != nullptr) {
    if (PyErr_ExceptionMatches(PyExc_OverflowError) != 0) {
      PyErr_Clear();
      throw agrimot::InvalidArgument("Tracker: " + field + " is out of the range of a double");
    }
    throw py::error_already_set();
  }
  return v;
}

/// An integer: Python's int or a numpy integer (not bool, not a float even if whole).
long long integer_value(py::handle value, const std::string& field) {
  if (is_boolean(value) || PyIndex_Check(value.ptr()) == 0) {
    wrong_type(field, "an integer", value);
  }
  const auto index = py::reinterpret_steal<py::object>(PyNumber_Index(value.ptr()));
  if (!index) throw py::error_already_set();
  int overflow = 0;
  const long long v = PyLong_AsLongLongAndOverflow(index.ptr(), &overflow);
  if (v == -1 && PyErr_Occurred() != nullptr) throw py::error_already_set();
  if (overflow != 0) {
    throw agrimot::InvalidArgument("Tracker: " + field + " = " +
                                   py::str(index).cast<std::string>() + " is out of range");
  }
  return v;
}

/// An integer within the range of a C++ int.
int int_value(py::handle value, const std::string& field) {
  const long long v = integer_value(value, field);
  if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max()) {
    throw agrimot::InvalidArgument("Tracker: " + field + " = " + std::to_string(v) +
                                   " is out of the range of a C++ int");
  }
  return static_cast<int>(v);
}

bool bool_value(py::handle value, const std::string& field) {
  if (!is_boolean(value)) wrong_type(field, "a bool", value);
  return PyObject_IsTrue(value.ptr()) == 1;
}

/// One of `choices` (two names), as a string.
std::string choice_value(py::handle value, const std::string& field, const char* first,
                         const char* second) {
  if (!PyUnicode_Check(value.ptr())) wrong_type(field, "a str", value);
  auto text = value.cast<std::string>();
  if (text != first && text != second) {
    throw agrimot::InvalidArgument("Tracker: " + field + " must be '" + first + "' or '" + second +
                                   "', not '" + text + "'");
  }
  return text;
}

/// Sets the field `name` of `config` from `value`.
void set_field(TrackerConfig& config, const std::string& name, py::handle value) {
  if (name == "cost") {
    config.cost = choice_value(value, name, "paper", "innovation") == "paper"
                      ? agrimot::CostModel::paper
                      : agrimot::CostModel::innovation;
  } else if (name == "gate_policy") {
    config.gate_policy = choice_value(value, name, "forbid", "unassigned_cost") == "forbid"
                             ? agrimot::GatePolicy::forbid
                             : agrimot::GatePolicy::unassigned_cost;
  } else if (name == "gate") {
    config.gate = real_value(value, name);
  } else if (name == "n_init") {
    config.n_init = int_value(value, name);
  } else if (name == "max_misses") {
    if (value.is_none()) {
      config.max_misses.reset();
    } else {
      config.max_misses = int_value(value, name);
    }
  } else if (name == "process_noise") {
    config.process_noise = real_value(value, name);
  } else if (name == "covariance_floor") {
    config.covariance_floor = real_value(value, name);
  } else if (name == "recovery_gate") {
    config.recovery_gate = real_value(value, name);
  } else if (name == "spatial_index") {
    config.spatial_index = bool_value(value, name);
  } else if (name == "index_cell") {
    config.index_cell = real_value(value, name);
  } else if (name == "max_pairs_per_frame") {
    const long long v = integer_value(value, name);
    if (v < 1) throw agrimot::InvalidArgument("TrackerConfig: max_pairs_per_frame must be >= 1");
    config.max_pairs_per_frame = static_cast<std::size_t>(v);
  } else {
    throw py::type_error("Tracker() got an unexpected keyword argument '" + name +
                         "'; the settings are " + field_names);
  }
}

}  // namespace

py::tuple tracker_preset_names() {
  py::tuple names(std::size(presets));
  for (std::size_t i = 0; i < std::size(presets); ++i) names[i] = py::str(presets[i].name);
  return names;
}

TrackerConfig tracker_config_from(const std::string& preset, const py::kwargs& overrides) {
  const Preset* found = nullptr;
  for (const Preset& p : presets) {
    if (preset == p.name) found = &p;
  }
  if (found == nullptr) {
    std::string names;
    for (const Preset& p : presets) names += std::string(names.empty() ? "" : ", ") + p.name;
    throw agrimot::InvalidArgument("Tracker: unknown preset '" + preset + "'; the presets are " +
                                   names);
  }
  TrackerConfig config = found->make();
  for (const auto& [key, value] : overrides) set_field(config, key.cast<std::string>(), value);
  return config;
}

py::dict tracker_config_dict(const TrackerConfig& config) {
  py::dict d;
  d["cost"] = config.cost == agrimot::CostModel::paper ? "paper" : "innovation";
  d["gate_policy"] =
      config.gate_policy == agrimot::GatePolicy::forbid ? "forbid" : "unassigned_cost";
  d["gate"] = config.gate;
  d["n_init"] = config.n_init;
  d["max_misses"] = config.max_misses ? py::object(py::int_(*config.max_misses)) : py::none();
  d["process_noise"] = config.process_noise;
  d["covariance_floor"] = config.covariance_floor;
  d["recovery_gate"] = config.recovery_gate;
  d["spatial_index"] = config.spatial_index;
  d["index_cell"] = config.index_cell;
  d["max_pairs_per_frame"] = config.max_pairs_per_frame;
  return d;
}

}  // namespace agrimot_python
