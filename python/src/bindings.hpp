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

/// agrimot.lift (Algorithm 1), agrimot.lift_config, agrimot.fit_sphere, agrimot.PinholeCamera and
/// agrimot.depth_to_cloud.
void bind_perception(pybind11::module_& m);

/// agrimot.evaluate_mot, agrimot.evaluate_mot_sequences, agrimot.count_errors and
/// agrimot.seen_object_counts.
void bind_metrics(pybind11::module_& m);

/// agrimot.simulate_plant and its SimulatedPlant and SimulatedFrame; after bind_perception (it
/// returns agrimot.PinholeCamera objects).
void bind_simulation(pybind11::module_& m);

}  // namespace agrimot_python
