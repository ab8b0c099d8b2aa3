#pragma once
/// \file
/// agrimot.Tracker's settings from Python: the named presets of agrimot::TrackerConfig, keyword
/// overrides of its fields by their C++ names, and the settings back as a dict.
#include <pybind11/pybind11.h>
#include <string>
#include "agrimot/track/tracker_config.hpp"

namespace agrimot_python {

/// The names of the presets, in the order the documentation lists them: ("paper", "recommended").
pybind11::tuple tracker_preset_names();

/// The preset `preset` with the fields named in `overrides` replaced. Raises
/// agrimot.InvalidArgument for an unknown preset or a value out of the range of its field's type,
/// TypeError for an unknown field or a value of the wrong type (a float for n_init, a number for
/// cost, ...). The combination is checked by the tracker that is built from it.
agrimot::TrackerConfig tracker_config_from(const std::string& preset,
                                           const pybind11::kwargs& overrides);

/// Every field of `config` by its C++ name: the enums as their names ("paper", "forbid", ...),
/// max_misses as None when tracks are kept for ever. Tracker(preset, **dict) rebuilds `config`.
pybind11::dict tracker_config_dict(const agrimot::TrackerConfig& config);

}  // namespace agrimot_python
