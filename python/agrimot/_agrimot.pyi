"""Type stub of agrimot's C++ extension, agrimot._agrimot (one section per part)."""

from typing import Any, Tuple, overload

import numpy as np
from numpy.typing import ArrayLike, NDArray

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
