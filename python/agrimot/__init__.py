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
    NumericalError,
    ParseError,
    TrackArrays,
    Tracker,
    __version__,
    linear_sum_assignment,
    sparse_assignment,
)

__all__ = [
    "Error",
    "FrameResult",
    "InvalidArgument",
    "NumericalError",
    "ParseError",
    "TrackArrays",
    "Tracker",
    "__version__",
    "linear_sum_assignment",
    "sparse_assignment",
]
