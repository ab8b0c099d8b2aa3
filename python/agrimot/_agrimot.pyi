"""Type stub of agrimot's C++ extension, agrimot._agrimot (one section per part)."""

from typing import Any, ClassVar, Dict, Optional, Tuple, Union, overload

import numpy as np
from numpy.typing import ArrayLike, NDArray

__version__: str

# --- errors ---

class Error(Exception):
    """Base class of every error agrimot raises."""

class InvalidArgument(Error, ValueError):
    """An argument of the wrong shape, size, dtype or value."""

class ParseError(Error, ValueError):
    """A file or string that is not in the expected format."""

class NumericalError(Error, ArithmeticError):
    """A computation whose result would be meaningless."""

# --- assign ---

def linear_sum_assignment(
    cost_matrix: ArrayLike, maximize: bool = False
) -> Tuple[NDArray[np.int64], NDArray[np.int64]]:
    """scipy.optimize.linear_sum_assignment's signature and semantics on agrimot's solver."""
    ...

@overload
def sparse_assignment(
    rows: ArrayLike,
    cols: ArrayLike,
    costs: ArrayLike,
    shape: Tuple[int, int],
    *,
    maximize: bool = False,
) -> Tuple[NDArray[np.int64], NDArray[np.int64]]:
    """Maximum-cardinality minimum-cost matching of the listed pairs."""
    ...

@overload
def sparse_assignment(
    matrix: Any, *, maximize: bool = False
) -> Tuple[NDArray[np.int64], NDArray[np.int64]]:
    """The same for a scipy.sparse matrix: its explicit entries are the allowed pairs."""
    ...

# --- tracker ---

class FrameResult:
    """What one Tracker.step did, as numpy arrays (N detections)."""

    @property
    def frame(self) -> int: ...
    @property
    def detection_track_ids(self) -> NDArray[np.int64]: ...
    @property
    def matched(self) -> NDArray[np.bool_]: ...
    @property
    def confirmed(self) -> NDArray[np.bool_]: ...
    @property
    def births(self) -> NDArray[np.int64]: ...
    @property
    def removals(self) -> NDArray[np.int64]: ...
    def __len__(self) -> int: ...

class TrackArrays:
    """The world model as numpy arrays, one row per track, in increasing id order."""

    @property
    def frame(self) -> int: ...
    @property
    def ids(self) -> NDArray[np.int64]: ...
    @property
    def status(self) -> NDArray[np.uint8]: ...
    @property
    def means(self) -> NDArray[np.float64]: ...
    @property
    def covs(self) -> NDArray[np.float64]: ...
    @property
    def labels(self) -> NDArray[np.int64]: ...
    @property
    def boxes(self) -> NDArray[np.float64]: ...
    @property
    def scores(self) -> NDArray[np.float64]: ...
    @property
    def hits(self) -> NDArray[np.int64]: ...
    @property
    def consecutive_hits(self) -> NDArray[np.int64]: ...
    @property
    def misses(self) -> NDArray[np.int64]: ...
    @property
    def age(self) -> NDArray[np.int64]: ...
    @property
    def last_frame(self) -> NDArray[np.int64]: ...
    def __len__(self) -> int: ...

class Tracker:
    """Multi-object tracker of static 3D objects: the paper's world model (agrimot::Tracker3d)."""

    TENTATIVE: ClassVar[int]
    CONFIRMED: ClassVar[int]
    MAX_DETECTIONS_PER_STEP: ClassVar[int]
    def __init__(
        self, preset: str = "recommended", **overrides: Union[str, float, int, bool, None]
    ) -> None: ...
    @staticmethod
    def presets() -> Tuple[str, ...]: ...
    def step(
        self,
        means: ArrayLike,
        covs: ArrayLike,
        stamp: float,
        boxes: Optional[ArrayLike] = None,
        labels: Optional[ArrayLike] = None,
        scores: Optional[ArrayLike] = None,
    ) -> FrameResult: ...
    def tracks(self, confirmed_only: bool = False) -> TrackArrays: ...
    @property
    def config(self) -> Dict[str, Union[str, float, int, bool, None]]: ...
    @property
    def frame(self) -> int: ...
    @property
    def confirmed_count(self) -> int: ...
    def __len__(self) -> int: ...
    def copy(self) -> "Tracker": ...
    def __copy__(self) -> "Tracker": ...
    def __deepcopy__(self, memo: Any) -> "Tracker": ...
    def state_text(self) -> str: ...
    @staticmethod
    def from_state_text(text: str) -> "Tracker": ...
    def __getstate__(self) -> str: ...
    def __setstate__(self, state: str) -> None: ...
