"""agrimot: 3D multi-object tracking world models for agro-food robots, from numpy.

The package wraps agrimot's C++ core (the extension ``agrimot._agrimot``). Every error it raises
derives from :class:`agrimot.Error`; :class:`agrimot.InvalidArgument` and
:class:`agrimot.ParseError` are also :class:`ValueError`, :class:`agrimot.NumericalError` is also
:class:`ArithmeticError`.
"""

from ._agrimot import (
    Error,
    FrameResult,
    InvalidArgument,
    LiftResult,
    NumericalError,
    ParseError,
    PinholeCamera,
    SimulatedFrame,
    SimulatedPlant,
    SphereFit,
    TrackArrays,
    Tracker,
    __version__,
    count_errors,
    depth_to_cloud,
    evaluate_mot,
    evaluate_mot_sequences,
    fit_sphere,
    lift,
    lift_config,
    linear_sum_assignment,
    seen_object_counts,
    simulate_plant,
    sparse_assignment,
)

__all__ = [
    "Error",
    "FrameResult",
    "InvalidArgument",
    "LiftResult",
    "NumericalError",
    "ParseError",
    "PinholeCamera",
    "SimulatedFrame",
    "SimulatedPlant",
    "SphereFit",
    "TrackArrays",
    "Tracker",
    "__version__",
    "count_errors",
    "depth_to_cloud",
    "evaluate_mot",
    "evaluate_mot_sequences",
    "fit_sphere",
    "lift",
    "lift_config",
    "linear_sum_assignment",
    "seen_object_counts",
    "simulate_plant",
    "sparse_assignment",
]
