// lift's and fit_sphere's settings from Python keywords, and back to a dict.
#include "lift_options.hpp"

#include <pybind11/numpy.h>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "agrimot/core/error.hpp"
#include "arrays.hpp"

namespace agrimot_python {

using agrimot::InvalidArgument;

namespace {

/// A float of a Python or numpy number (bools and ints included); TypeError otherwise.
double number_of(py::handle v, const std::string& name) {
  if (py::isinstance<py::str>(v) || py::isinstance<py::bytes>(v) || v.is_none()) {
    throw py::type_error(name + " must be a number");
  }
  const double x = PyFloat_AsDouble(v.ptr());
  if (x == -1.0 && PyErr_Occurred()) {
    PyErr_Clear();
    throw py::type_error(name + " must be a number, not " +
                         std::string(py::str(v.get_type().attr("__name__"))));
  }
  return x;
}

/// An integer of a Python or numpy integer in [lowest, highest]; TypeError for another type,
/// InvalidArgument outside the range.
long long integer_of(py::handle v, const std::string& name, long long lowest, long long highest) {
  if (py::isinstance<py::str>(v) || py::isinstance<py::bytes>(v) || v.is_none()) {
    throw py::type_error(name + " must be an integer");
  }
  PyObject* index = PyNumber_Index(v.ptr());
  if (index == nullptr) {
    PyErr_Clear();
    throw py::type_error(name + " must be an integer, not " +
                         std::string(py::str(v.get_type().attr("__name__"))));
  }
  int overflow = 0;
  const long long x = PyLong_AsLongLongAndOverflow(index, &overflow);
  Py_DECREF(index);
  if (overflow != 0 || x < lowest || x > highest) {
    throw InvalidArgument(name + " must be in [" + std::to_string(lowest) + ", " +
                          std::to_string(highest) + "]");
  }
  return x;
}

/// A bool of a Python or numpy bool; TypeError otherwise (an int is not taken for a flag).
bool flag_of(py::handle v, const std::string& name) {
  const py::object numpy_bool = py::module_::import("numpy").attr("bool_");
  if (!PyBool_Check(v.ptr()) && !py::isinstance(v, numpy_bool)) {
    throw py::type_error(name + " must be True or False");
  }
  return v.cast<bool>();
}

/// A str of `v`; TypeError otherwise.
std::string text_of(py::handle v, const std::string& name) {
  if (!py::isinstance<py::str>(v)) throw py::type_error(name + " must be a str");
  return v.cast<std::string>();
}

/// A (rows, cols) float64 array of `v`, InvalidArgument for another shape.
Float64Array matrix_of(py::handle v, const std::string& name, py::ssize_t rows, py::ssize_t cols) {
  const Float64Array a = as_float64(v, name.c_str());
  require_shape(a, name.c_str(), {rows, cols});
  return a;
}

/// `value` as a dict, TypeError otherwise.
py::dict dict_of(py::handle value, const std::string& name) {
  if (!py::isinstance<py::dict>(value)) {
    throw py::type_error(name + " must be a dict of settings");
  }
  return py::reinterpret_borrow<py::dict>(value);
}

/// Applies the entries of the dict `noise` (DepthNoiseModel field names) to `n`.
void apply_noise(py::handle noise, agrimot::DepthNoiseModel& n, const std::string& where) {
  for (const auto& item : dict_of(noise, where)) {
    const std::string key = py::str(item.first);
    const std::string name = where + "['" + key + "']";
    if (key == "range_sigma_offset") {
      n.range_sigma_offset = number_of(item.second, name);
    } else if (key == "range_sigma_slope") {
      n.range_sigma_slope = number_of(item.second, name);
    } else if (key == "lateral_sigma_slope") {
      n.lateral_sigma_slope = number_of(item.second, name);
    } else if (key == "extrinsic_sigma") {
      n.extrinsic_sigma = number_of(item.second, name);
    } else {
      throw py::type_error(where + " has no setting '" + key +
                           "' (range_sigma_offset, range_sigma_slope, lateral_sigma_slope, "
                           "extrinsic_sigma)");
    }
  }
}

/// The ROI of a (2, 3) [lower, upper] array; None is no ROI (every side unbounded).
agrimot::Roid roi_of(py::handle value) {
  agrimot::Roid roi;  // unbounded
  if (value.is_none()) return roi;
  const Float64Array a = matrix_of(value, "roi", 2, 3);
  for (int i = 0; i < 3; ++i) {
    roi.lower(i) = a.at(0, i);
    roi.upper(i) = a.at(1, i);
  }
  return roi;
}

/// A (3, 3) float64 array of `m`.
py::array_t<double> matrix_array(const Eigen::Matrix3d& m) {
  py::array_t<double> out({3, 3});
  auto o = out.mutable_unchecked<2>();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) o(r, c) = m(r, c);
  }
  return out;
}

}  // namespace

agrimot::SphereResidual residual_from(const std::string& name) {
  if (name == "surface") return agrimot::SphereResidual::surface;
  if (name == "range") return agrimot::SphereResidual::range;
  throw InvalidArgument("residual must be 'surface' or 'range', not '" + name + "'");
}

void check_fit_options(const agrimot::SphereFitOptions& options) {
  agrimot::detail::check_sphere_fit_input(std::vector<Eigen::Vector3d>{}, options);
}

void apply_fit_options(py::handle fit, agrimot::SphereFitOptions& o, const std::string& where) {
  constexpr long long int_max = std::numeric_limits<int>::max();
  for (const auto& item : dict_of(fit, where)) {
    const std::string key = py::str(item.first);
    const std::string name = where + "['" + key + "']";
    const py::handle v = item.second;
    if (key == "residual") {
      o.residual = residual_from(text_of(v, name));
    } else if (key == "max_iterations") {
      o.max_iterations = static_cast<int>(integer_of(v, name, 0, int_max));
    } else if (key == "step_tolerance") {
      o.step_tolerance = number_of(v, name);
    } else if (key == "degeneracy_tolerance") {
      o.degeneracy_tolerance = number_of(v, name);
    } else if (key == "ransac") {
      o.ransac = flag_of(v, name);
    } else if (key == "inlier_threshold") {
      o.inlier_threshold = number_of(v, name);
    } else if (key == "ransac_max_samples") {
      o.ransac_max_samples = static_cast<int>(integer_of(v, name, 1, int_max));
    } else if (key == "ransac_confidence") {
      o.ransac_confidence = number_of(v, name);
    } else if (key == "min_radius") {
      o.min_radius = number_of(v, name);
    } else if (key == "max_radius") {
      o.max_radius = number_of(v, name);
    } else if (key == "seed") {
      o.seed =
          static_cast<std::uint64_t>(integer_of(v, name, 0, std::numeric_limits<long long>::max()));
    } else {
      throw py::type_error(where + " has no setting '" + key +
                           "' (residual, max_iterations, step_tolerance, degeneracy_tolerance, "
                           "ransac, inlier_threshold, ransac_max_samples, ransac_confidence, "
                           "min_radius, max_radius, seed)");
    }
  }
}

py::dict fit_options_dict(const agrimot::SphereFitOptions& o) {
  py::dict d;
  d["residual"] = o.residual == agrimot::SphereResidual::range ? "range" : "surface";
  d["max_iterations"] = o.max_iterations;
  d["step_tolerance"] = o.step_tolerance;
  d["degeneracy_tolerance"] = o.degeneracy_tolerance;
  d["ransac"] = o.ransac;
  d["inlier_threshold"] = o.inlier_threshold;
  d["ransac_max_samples"] = o.ransac_max_samples;
  d["ransac_confidence"] = o.ransac_confidence;
  d["min_radius"] = o.min_radius;
  d["max_radius"] = o.max_radius;
  d["seed"] = o.seed;
  return d;
}

agrimot::LiftConfig lift_config_from(const std::string& preset, const py::dict& overrides) {
  agrimot::LiftConfig c;
  if (preset == "paper") {
    c = agrimot::LiftConfig::paper();
  } else if (preset == "recommended") {
    c = agrimot::LiftConfig::recommended();
  } else {
    throw InvalidArgument("preset must be 'paper' or 'recommended', not '" + preset + "'");
  }
  for (const auto& item : overrides) {
    const std::string key = py::str(item.first);
    const py::handle v = item.second;
    if (key == "radius_min") {
      c.radius_min = number_of(v, key);
    } else if (key == "radius_max") {
      c.radius_max = number_of(v, key);
    } else if (key == "fit") {
      apply_fit_options(v, c.fit, "fit");
    } else if (key == "max_fit_points") {
      c.max_fit_points =
          static_cast<std::size_t>(integer_of(v, key, 0, std::numeric_limits<long long>::max()));
    } else if (key == "covariance") {
      const std::string model = text_of(v, key);
      if (model == "fixed") {
        c.covariance = agrimot::CovarianceModel::fixed;
      } else if (model == "sensor") {
        c.covariance = agrimot::CovarianceModel::sensor;
      } else {
        throw InvalidArgument("covariance must be 'fixed' or 'sensor', not '" + model + "'");
      }
    } else if (key == "fixed_covariance") {
      const Float64Array m = matrix_of(v, key, 3, 3);
      for (int r = 0; r < 3; ++r) {
        for (int col = 0; col < 3; ++col) c.fixed_covariance(r, col) = m.at(r, col);
      }
    } else if (key == "noise") {
      apply_noise(v, c.noise, "noise");
    } else if (key == "centroid_offset_factor") {
      c.centroid_offset_factor = number_of(v, key);
    } else if (key == "centroid_sigma_factor") {
      c.centroid_sigma_factor = number_of(v, key);
    } else if (key == "roi") {
      c.roi = roi_of(v);
    } else {
      throw py::type_error("unexpected keyword argument '" + key +
                           "' (the settings are radius_min, radius_max, fit, max_fit_points, "
                           "covariance, fixed_covariance, noise, centroid_offset_factor, "
                           "centroid_sigma_factor, roi)");
    }
  }
  c.check();
  check_fit_options(c.fit);
  return c;
}

py::dict lift_config_dict(const agrimot::LiftConfig& c) {
  py::dict d;
  d["radius_min"] = c.radius_min;
  d["radius_max"] = c.radius_max;
  d["fit"] = fit_options_dict(c.fit);
  d["max_fit_points"] = c.max_fit_points;
  d["covariance"] = c.covariance == agrimot::CovarianceModel::fixed ? "fixed" : "sensor";
  d["fixed_covariance"] = matrix_array(c.fixed_covariance);
  py::dict noise;
  noise["range_sigma_offset"] = c.noise.range_sigma_offset;
  noise["range_sigma_slope"] = c.noise.range_sigma_slope;
  noise["lateral_sigma_slope"] = c.noise.lateral_sigma_slope;
  noise["extrinsic_sigma"] = c.noise.extrinsic_sigma;
  d["noise"] = noise;
  d["centroid_offset_factor"] = c.centroid_offset_factor;
  d["centroid_sigma_factor"] = c.centroid_sigma_factor;
  py::array_t<double> roi({2, 3});
  auto r = roi.mutable_unchecked<2>();
  for (int i = 0; i < 3; ++i) {
    r(0, i) = c.roi.lower(i);
    r(1, i) = c.roi.upper(i);
  }
  d["roi"] = roi;
  return d;
}

}  // namespace agrimot_python
