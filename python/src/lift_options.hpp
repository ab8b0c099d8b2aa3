#pragma once
/// \file
/// agrimot::LiftConfig and agrimot::SphereFitOptions from Python keywords and back: a preset name
/// plus overrides named as the C++ fields, and the complete settings as a dict that the same
/// keywords accept again.
#include <pybind11/pybind11.h>
#include <string>
#include "agrimot/perception/lift.hpp"
#include "agrimot/perception/sphere_fit.hpp"

namespace agrimot_python {

namespace py = pybind11;

/// The settings of `preset` ("paper" or "recommended") with `overrides` applied, checked
/// (LiftConfig::check and the fit options' own checks). Overrides are the fields of LiftConfig:
/// radius_min, radius_max, max_fit_points, covariance ("fixed" | "sensor"), fixed_covariance
/// (3, 3), centroid_offset_factor, centroid_sigma_factor, roi ((2, 3) [lower, upper], or None for
/// no ROI), and the nested fit and noise as dicts of some of their fields (the others keep the
/// preset's values). Raises TypeError for an unknown name or a value of the wrong type,
/// InvalidArgument for an unknown preset or a value out of its domain.
agrimot::LiftConfig lift_config_from(const std::string& preset, const py::dict& overrides);

/// Every setting of `config` as a dict of the names lift_config_from accepts.
py::dict lift_config_dict(const agrimot::LiftConfig& config);

/// Applies the entries of the dict `fit` (SphereFitOptions field names) to `options`; `where`
/// names the dict in errors.
void apply_fit_options(py::handle fit, agrimot::SphereFitOptions& options,
                       const std::string& where);

/// Every field of `options` as a dict.
py::dict fit_options_dict(const agrimot::SphereFitOptions& options);

/// "surface" or "range".
agrimot::SphereResidual residual_from(const std::string& name);

/// Raises InvalidArgument when a fit with `options` would (SphereFitOptions' checks).
void check_fit_options(const agrimot::SphereFitOptions& options);

}  // namespace agrimot_python
