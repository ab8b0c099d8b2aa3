"""agrimot.linear_sum_assignment and agrimot.sparse_assignment against SciPy and brute force.

Every optimum is checked by its total cost, never by its indices (ties make optimal assignments
differ): against scipy.optimize.linear_sum_assignment on the very same matrices, against
scipy.sparse.csgraph.min_weight_full_bipartite_matching, and against an enumeration of every
matching on small matrices. Integer costs must give equal totals exactly; float totals must agree
to a tolerance derived from the costs' magnitude.
"""

import itertools
import threading
import time

import numpy as np
import pytest
import scipy.sparse
from scipy.optimize import linear_sum_assignment as scipy_lsa
from scipy.sparse.csgraph import min_weight_full_bipartite_matching

import agrimot

EPS = np.finfo(np.float64).eps


def tolerance(cost):
    """How far apart two optimal totals of `cost` may lie in float64: the solver's dual potentials
    carry a rounding error of a few eps times the largest |cost| per augmentation, and there are
    at most min(shape) of them per total."""
    finite = np.abs(cost[np.isfinite(cost)])
    scale = float(finite.max()) if finite.size else 0.0
    k = min(cost.shape)
    return 16.0 * (k + 1) ** 2 * EPS * max(scale, 1.0)


def check_assignment(cost, row_ind, col_ind, expected_pairs=None, forbidden=np.inf):
    """Asserts that (row_ind, col_ind) is a valid assignment of the 2-D float64 `cost`."""
    rows, cols = cost.shape
    pairs = min(rows, cols) if expected_pairs is None else expected_pairs
    for a in (row_ind, col_ind):
        assert isinstance(a, np.ndarray)
        assert a.dtype == np.int64
        assert a.shape == (pairs,)
    assert np.all(np.diff(row_ind) > 0), "row_ind must be sorted and distinct"
    assert len(set(col_ind.tolist())) == pairs, "columns must be distinct"
    assert np.all((row_ind >= 0) & (row_ind < rows))
    assert np.all((col_ind >= 0) & (col_ind < cols))
    if expected_pairs is None and rows <= cols:
        assert np.array_equal(row_ind, np.arange(rows))
    assert not np.any(cost[row_ind, col_ind] == forbidden), "a forbidden pair was assigned"


def total(cost, row_ind, col_ind):
    """The float64 sum of the assigned costs."""
    return float(cost[row_ind, col_ind].sum())


def exact_total(cost, row_ind, col_ind):
    """The sum of integer costs as a Python int (no rounding)."""
    return sum(int(x) for x in cost[row_ind, col_ind])


def assert_same_optimum(cost, maximize=False):
    """Solves `cost` with both libraries; both must fail alike or reach the same total."""
    as_float = np.asarray(cost, dtype=np.float64)
    try:
        expected = scipy_lsa(cost, maximize=maximize)
    except ValueError:
        with pytest.raises(ValueError, match="infeasible"):
            agrimot.linear_sum_assignment(cost, maximize=maximize)
        return False
    row_ind, col_ind = agrimot.linear_sum_assignment(cost, maximize=maximize)
    check_assignment(as_float, row_ind, col_ind, forbidden=-np.inf if maximize else np.inf)
    if np.issubdtype(np.asarray(cost).dtype, np.integer):
        assert exact_total(cost, row_ind, col_ind) == exact_total(cost, *expected)
    else:
        ours, theirs = total(as_float, row_ind, col_ind), total(as_float, *expected)
        assert abs(ours - theirs) <= tolerance(as_float), (ours, theirs)
    return True


def random_shape(rng, largest):
    """(rows, cols), each uniform in 0 .. largest."""
    return int(rng.integers(0, largest + 1)), int(rng.integers(0, largest + 1))


# --- linear_sum_assignment: optimum -----------------------------------------------------------


def test_the_scipy_documentation_example_by_hand():
    # Rows 0, 1, 2 take columns 1, 0, 2: 1 + 2 + 2 = 5, the least of the six permutations.
    cost = np.array([[4, 1, 3], [2, 0, 5], [3, 2, 2]])
    row_ind, col_ind = agrimot.linear_sum_assignment(cost)
    assert row_ind.tolist() == [0, 1, 2]
    assert exact_total(cost, row_ind, col_ind) == 5


def test_uniform_random_matrices_of_every_small_shape_match_scipy():
    rng = np.random.default_rng(1)
    for _ in range(1500):
        cost = rng.random(random_shape(rng, 12))
        assert_same_optimum(cost)
    for _ in range(40):
        cost = rng.normal(0.0, 1e3, size=random_shape(rng, 60))
        assert_same_optimum(cost)


def test_integer_costs_with_many_ties_give_exactly_scipys_total():
    rng = np.random.default_rng(2)
    for _ in range(1000):
        high = int(rng.choice([2, 4, 100, 10**6]))
        cost = rng.integers(-high, high, size=random_shape(rng, 10))
        assert_same_optimum(cost)


def test_rectangular_both_ways():
    rng = np.random.default_rng(3)
    for rows, cols in [(1, 40), (40, 1), (5, 17), (17, 5), (30, 90), (90, 30)]:
        for _ in range(10):
            cost = rng.random((rows, cols))
            assert_same_optimum(cost)
            assert_same_optimum(np.round(cost * 4).astype(np.int64))


def test_brute_force_on_tiny_matrices_with_forbidden_pairs():
    # Every injective map of the shorter side into the longer one, the forbidden ones skipped.
    rng = np.random.default_rng(4)
    for _ in range(300):
        rows, cols = int(rng.integers(1, 5)), int(rng.integers(1, 5))
        cost = rng.integers(0, 5, size=(rows, cols)).astype(np.float64)
        cost[rng.random((rows, cols)) < 0.3] = np.inf
        k = min(rows, cols)
        best = np.inf
        for picked in itertools.permutations(range(max(rows, cols)), k):
            pairs = [(i, j) for i, j in zip(range(k), picked)]
            if rows > cols:
                pairs = [(j, i) for i, j in pairs]
            best = min(best, sum(cost[i, j] for i, j in pairs))
        if np.isinf(best):
            with pytest.raises(ValueError, match="cost matrix is infeasible"):
                agrimot.linear_sum_assignment(cost)
        else:
            row_ind, col_ind = agrimot.linear_sum_assignment(cost)
            check_assignment(cost, row_ind, col_ind)
            assert total(cost, row_ind, col_ind) == best


def test_forbidden_entries_feasible_and_infeasible_like_scipy():
    rng = np.random.default_rng(5)
    outcomes = []
    for _ in range(1200):
        cost = rng.random(random_shape(rng, 9))
        cost[rng.random(cost.shape) < rng.choice([0.1, 0.4, 0.7, 0.9])] = np.inf
        outcomes.append(assert_same_optimum(cost))
    # Both kinds occurred, so both branches were compared.
    assert 100 < sum(outcomes) < len(outcomes) - 100


def test_all_forbidden_and_empty_matrices():
    with pytest.raises(ValueError, match="cost matrix is infeasible"):
        agrimot.linear_sum_assignment(np.full((1, 1), np.inf))
    with pytest.raises(ValueError, match="cost matrix is infeasible"):
        agrimot.linear_sum_assignment(np.array([[1.0, np.inf, np.inf], [1.0, np.inf, np.inf]]))
    for shape in [(0, 0), (0, 5), (5, 0)]:
        for maximize in (False, True):
            row_ind, col_ind = agrimot.linear_sum_assignment(np.zeros(shape), maximize=maximize)
            assert row_ind.dtype == col_ind.dtype == np.int64
            assert row_ind.shape == col_ind.shape == (0,)


# --- linear_sum_assignment: dtypes and layouts -----------------------------------------------


@pytest.mark.parametrize(
    "dtype",
    [np.float64, np.float32, np.float16, np.int8, np.int16, np.int32, np.int64, np.uint8,
     np.uint16, np.uint32, np.uint64, np.bool_, ">f8", "<f4", ">i4"])
def test_every_real_dtype_gives_scipys_total(dtype):
    rng = np.random.default_rng(6)
    for _ in range(60):
        shape = random_shape(rng, 8)
        if np.dtype(dtype).kind == "f":
            cost = rng.random(shape).astype(dtype)
        elif np.dtype(dtype).kind == "b":
            cost = rng.random(shape) < 0.5
        else:
            cost = rng.integers(0, 100, size=shape).astype(dtype)
        assert_same_optimum(cost)


def test_uint64_beyond_int64_converts_as_scipy():
    cost = np.array([[2**64 - 1, 2, 7], [3, 4, 2**63]], dtype=np.uint64)
    row_ind, col_ind = agrimot.linear_sum_assignment(cost)
    expected = scipy_lsa(cost)
    assert exact_total(cost, row_ind, col_ind) == exact_total(cost, *expected)


def layouts(matrix):
    """The same values in C order, Fortran order, and as views of every kind of stride."""
    rows, cols = matrix.shape
    wide = np.zeros((rows, 2 * cols))
    wide[:, ::2] = matrix
    tall = np.zeros((2 * rows, cols), order="F")
    tall[::2, :] = matrix
    unaligned = np.frombuffer(b"\0" + matrix.tobytes(), dtype=np.float64, offset=1)
    yield "C", np.ascontiguousarray(matrix)
    yield "F", np.asfortranarray(matrix)
    yield "columns ::2", wide[:, ::2]
    yield "rows ::2", tall[::2, :]
    yield "reversed", np.ascontiguousarray(matrix[::-1, ::-1])[::-1, ::-1]
    yield "transpose of C", np.ascontiguousarray(matrix.T).T
    yield "unaligned", unaligned.reshape(rows, cols)
    yield "list", matrix.tolist()


def test_every_layout_gives_the_same_total_as_scipy():
    rng = np.random.default_rng(7)
    for shape in [(1, 1), (1, 6), (6, 1), (4, 9), (9, 4), (13, 13)]:
        for _ in range(8):
            for maximize in (False, True):
                matrix = rng.random(shape)
                matrix[rng.random(shape) < 0.2] = -np.inf if maximize else np.inf
                for _, cost in layouts(matrix):
                    assert_same_optimum(cost, maximize=maximize)


def test_the_input_is_never_changed_and_may_be_read_only():
    rng = np.random.default_rng(8)
    for shape in [(5, 8), (8, 5)]:
        for order in "CF":
            for dtype in (np.float64, np.float32):
                cost = np.asarray(rng.random(shape), dtype=dtype, order=order)
                cost[0, 0] = -np.inf
                copy = cost.copy()
                cost.setflags(write=False)
                agrimot.linear_sum_assignment(cost, maximize=True)
                agrimot.linear_sum_assignment(np.where(np.isinf(cost), 1.0, cost))
                assert np.array_equal(cost, copy)


# --- linear_sum_assignment: maximize -----------------------------------------------------------


def test_maximize_matches_scipy():
    rng = np.random.default_rng(9)
    outcomes = []
    for _ in range(800):
        cost = rng.random(random_shape(rng, 9)) * 10 - 5
        if rng.random() < 0.5:
            cost[rng.random(cost.shape) < 0.7] = -np.inf
        outcomes.append(assert_same_optimum(cost, maximize=True))
        assert_same_optimum(np.round(cost[np.isfinite(cost).all(axis=1)]).astype(int),
                            maximize=True)
    assert 50 < sum(outcomes) < len(outcomes) - 50


def test_maximize_forbids_minus_inf_and_rejects_plus_inf_like_scipy():
    cost = np.array([[1.0, -np.inf], [-np.inf, 2.0]])
    row_ind, col_ind = agrimot.linear_sum_assignment(cost, maximize=True)
    assert col_ind.tolist() == [0, 1]
    bad = np.array([[1.0, np.inf], [np.inf, 2.0]])
    with pytest.raises(ValueError):
        scipy_lsa(bad, maximize=True)
    with pytest.raises(agrimot.InvalidArgument, match=r"cost\(0, 1\) is \+inf"):
        agrimot.linear_sum_assignment(bad, maximize=True)
    with pytest.raises(ValueError, match="cost matrix is infeasible"):
        agrimot.linear_sum_assignment(np.full((2, 2), -np.inf), maximize=True)


def test_maximize_is_read_as_scipy_reads_it():
    cost = np.array([[1.0, 2.0], [4.0, 3.0]])  # minimum: the diagonal (4), maximum: the other (6)
    for truthy in (True, 1, "yes", np.bool_(True)):
        assert agrimot.linear_sum_assignment(cost, truthy)[1].tolist() == [1, 0]
    for falsy in (False, 0, None, ""):
        assert agrimot.linear_sum_assignment(cost, maximize=falsy)[1].tolist() == [0, 1]


# --- linear_sum_assignment: errors -------------------------------------------------------------


@pytest.mark.parametrize("value", [np.nan, -np.inf])
def test_nan_and_minus_inf_raise_value_error_like_scipy(value):
    cost = np.ones((3, 4))
    cost[1, 2] = value
    with pytest.raises(ValueError):
        scipy_lsa(cost)
    with pytest.raises(agrimot.InvalidArgument, match=r"cost\(1, 2\)"):
        agrimot.linear_sum_assignment(cost)
    with pytest.raises(agrimot.InvalidArgument, match=r"cost\(2, 1\)"):
        agrimot.linear_sum_assignment(cost.T)
    if np.isnan(value):
        with pytest.raises(agrimot.InvalidArgument, match="NaN"):
            agrimot.linear_sum_assignment(cost, maximize=True)


def test_costs_beyond_1e300_are_refused_where_scipy_takes_them():
    # A documented difference: agrimot bounds |cost| by 1e300, SciPy takes any finite double.
    cost = np.array([[1e301, 1.0], [1.0, 1e301]])
    assert scipy_lsa(cost)[1].tolist() == [1, 0]
    for given in (cost, -cost):
        with pytest.raises(agrimot.InvalidArgument, match="1e300"):
            agrimot.linear_sum_assignment(given)
        with pytest.raises(agrimot.InvalidArgument, match="1e300"):
            agrimot.linear_sum_assignment(given, maximize=True)
    assert agrimot.linear_sum_assignment(cost / 10)[1].tolist() == [1, 0]


@pytest.mark.parametrize("shape", [(), (3,), (0,), (2, 2, 2), (1, 1, 1, 1)])
def test_anything_but_a_matrix_raises_value_error_like_scipy(shape):
    cost = np.ones(shape)
    with pytest.raises(ValueError):
        scipy_lsa(cost)
    with pytest.raises(agrimot.InvalidArgument, match="2-D"):
        agrimot.linear_sum_assignment(cost)


@pytest.mark.parametrize(
    "cost",
    [np.ones((2, 2), dtype=np.complex128), np.ones((2, 2), dtype=object),
     np.array([["a", "b"], ["c", "d"]]), np.ones((2, 2), dtype=np.longdouble),
     np.zeros((2, 2), dtype="datetime64[s]")],
    ids=["complex", "object", "str", "longdouble", "datetime"])
def test_dtypes_scipy_refuses_raise_type_error(cost):
    if cost.dtype.kind == "f" and cost.dtype.itemsize <= 8:
        pytest.skip("long double is double on this platform")
    with pytest.raises(TypeError):
        scipy_lsa(cost)
    with pytest.raises(TypeError):
        agrimot.linear_sum_assignment(cost)


@pytest.mark.parametrize(
    "cost",
    [[[2**70, 1], [1, 1]], ((1, 2.5), (True, 4)), [[1.0, 2.0], [3.0]], [["a", "b"], ["c", "d"]],
     [[1j, 2], [3, 4]], [[None, 1], [1, 1]], [[]], 5.0],
    ids=["beyond int64", "tuples", "ragged", "str", "complex", "None", "empty", "scalar"])
def test_lists_are_read_as_scipy_reads_them(cost):
    # numpy reads a list as float64 directly (Python ints beyond int64 too) and raises its own
    # error for what is no number; SciPy does the same, and so must we.
    try:
        expected = scipy_lsa(cost)
    except (TypeError, ValueError) as e:
        with pytest.raises(type(e)):
            agrimot.linear_sum_assignment(cost)
        return
    row_ind, col_ind = agrimot.linear_sum_assignment(cost)
    dense = np.array(cost, dtype=np.float64)
    assert total(dense, row_ind, col_ind) == total(dense, *expected)


def test_huge_sizes_raise_instead_of_crashing():
    zero = np.zeros(1)
    claims = np.lib.stride_tricks.as_strided(zero, shape=(2**20, 2**20), strides=(0, 0))
    with pytest.raises(MemoryError):
        agrimot.linear_sum_assignment(claims)
    with pytest.raises(MemoryError):
        agrimot.linear_sum_assignment(claims, maximize=True)
    tall = np.lib.stride_tricks.as_strided(zero, shape=(2**31, 2), strides=(0, 0))
    with pytest.raises(agrimot.InvalidArgument, match="exceeds"):
        agrimot.linear_sum_assignment(tall)


# --- linear_sum_assignment: the GIL and the docstrings -------------------------------------------


def test_the_gil_is_released_while_solving():
    # While another thread solves, this one keeps running: the longest pause it sees is far shorter
    # than the solve. Were the GIL held, one pause would last the whole solve. Tried a few times,
    # for a host busy with other work may pause a thread by itself.
    cost = np.random.default_rng(10).random((1500, 1500))
    start = time.perf_counter()
    agrimot.linear_sum_assignment(cost)
    alone = time.perf_counter() - start
    longest = []
    for _ in range(3):
        done = threading.Event()
        worker = threading.Thread(
            target=lambda: (agrimot.linear_sum_assignment(cost), done.set()))
        last = time.perf_counter()
        worker.start()
        pause = 0.0
        while not done.is_set():
            now = time.perf_counter()
            pause = max(pause, now - last)
            last = now
        worker.join()
        longest.append(pause)
        if pause < 0.4 * alone:
            return
    pytest.fail(f"the longest pause ({longest} s) lasted most of a solve ({alone} s)")


def test_help_shows_signatures_and_numpy_style_docstrings():
    for function, signature in [
            (agrimot.linear_sum_assignment, "linear_sum_assignment(cost_matrix, maximize=False)"),
            (agrimot.sparse_assignment, "sparse_assignment(rows, cols, costs, shape, *, "
                                        "maximize=False)")]:
        doc = function.__doc__
        assert doc.startswith(signature)
        for section in ("Parameters\n----------", "Returns\n-------", "Raises\n------"):
            assert section in doc
        assert "Releases the GIL" in doc


# --- sparse_assignment ------------------------------------------------------------------------

LARGE = 1e6  # a stand-in for forbidden pairs in dense references: beyond any total of real costs


def random_sparse(rng, rows, cols, density, low=0.0, high=10.0):
    """Distinct random pairs of a rows x cols matrix, in shuffled order, with costs."""
    mask = rng.random((rows, cols)) < density
    r, c = np.nonzero(mask)
    order = rng.permutation(r.size)
    r, c = r[order], c[order]
    return r, c, rng.uniform(low, high, size=r.size)


def dense_reference(r, c, costs, shape):
    """The maximum-cardinality minimum-cost matching's size and cost, by SciPy on the dense matrix
    with LARGE for every forbidden pair: each pair of LARGE costs more than any total of real
    ones, so SciPy's optimum takes as few of them as possible and then the cheapest real pairs."""
    dense = np.full(shape, LARGE)
    finite = np.isfinite(costs)
    dense[r[finite], c[finite]] = costs[finite]
    if min(shape) == 0:
        return 0, 0.0
    picked = dense[scipy_lsa(dense)]
    real = picked < LARGE
    return int(real.sum()), float(picked[real].sum())


def check_sparse(r, c, costs, shape, row_ind, col_ind):
    """The matching is valid: distinct sorted rows, distinct columns, listed finite pairs only.
    Returns its size and total."""
    assert row_ind.dtype == col_ind.dtype == np.int64
    assert row_ind.shape == col_ind.shape
    assert np.all(np.diff(row_ind) > 0)
    assert len(set(col_ind.tolist())) == col_ind.size
    listed = {(int(i), int(j)): float(x) for i, j, x in zip(r, c, costs)}
    picked = [listed[(int(i), int(j))] for i, j in zip(row_ind, col_ind)]
    assert all(np.isfinite(picked))
    assert col_ind.size <= min(shape)
    return col_ind.size, float(sum(picked))


def test_sparse_matches_brute_force_on_tiny_problems():
    # Every matching of the allowed pairs, by enumeration: the largest ones, and the cheapest of
    # those.
    rng = np.random.default_rng(11)
    for _ in range(250):
        shape = (int(rng.integers(0, 5)), int(rng.integers(0, 5)))
        r, c, costs = random_sparse(rng, *shape, density=rng.random(), high=4.0)
        costs = np.round(costs)
        costs[rng.random(costs.size) < 0.15] = np.inf
        pairs = [(int(i), int(j), x) for i, j, x in zip(r, c, costs) if np.isfinite(x)]
        best = (0, 0.0)
        for size in range(1, min(shape) + 1):
            for chosen in itertools.combinations(pairs, size):
                if len({p[0] for p in chosen}) == size and len({p[1] for p in chosen}) == size:
                    candidate = (size, sum(p[2] for p in chosen))
                    if candidate[0] > best[0] or (candidate[0] == best[0] and
                                                  candidate[1] < best[1]):
                        best = candidate
        got = check_sparse(r, c, costs, shape, *agrimot.sparse_assignment(r, c, costs, shape))
        assert got == best


def test_sparse_matches_scipy_on_the_dense_form():
    rng = np.random.default_rng(12)
    partial = 0
    for _ in range(600):
        shape = random_shape(rng, 25)
        r, c, costs = random_sparse(rng, *shape, density=rng.choice([0.05, 0.15, 0.5, 1.0]))
        costs[rng.random(costs.size) < 0.05] = np.inf
        found = agrimot.sparse_assignment(r, c, costs, shape)
        size, cost = check_sparse(r, c, costs, shape, *found)
        expected_size, expected_cost = dense_reference(r, c, costs, shape)
        assert size == expected_size
        assert abs(cost - expected_cost) <= 1e-9 * max(1.0, size)
        partial += size < min(shape)
    assert partial > 100  # problems without a full matching were among them


def test_sparse_matches_min_weight_full_bipartite_matching_where_it_applies():
    rng = np.random.default_rng(13)
    full = 0
    for _ in range(300):
        shape = random_shape(rng, 20)
        if min(shape) == 0:
            continue
        r, c, costs = random_sparse(rng, *shape, density=rng.choice([0.1, 0.3, 0.8]), low=1.0)
        matrix = scipy.sparse.csr_matrix((costs, (r, c)), shape=shape)
        row_ind, col_ind = agrimot.sparse_assignment(r, c, costs, shape)
        size, cost = check_sparse(r, c, costs, shape, row_ind, col_ind)
        try:
            expected = min_weight_full_bipartite_matching(matrix)
        except ValueError:  # no full matching: agrimot returns a smaller one instead
            assert size < min(shape)
            continue
        full += 1
        assert size == min(shape)
        assert abs(cost - float(matrix[expected].sum())) <= 1e-9 * size
    assert full > 50


def test_sparse_and_dense_agree_on_gated_scenes():
    # Fruit and their noisy detections, squared distances over (1 cm)^2 gated at 7.81 (the
    # chi-square 95 % quantile for 3 degrees of freedom): what the tracker solves.
    rng = np.random.default_rng(14)
    for n in (10, 60, 200):
        fruit = rng.random((n, 3)) * [0.2, 0.2, 0.6]
        seen = fruit[rng.permutation(n)[: n - n // 10]]
        detections = seen + rng.normal(0.0, 0.01, size=seen.shape)
        d2 = ((fruit[:, None, :] - detections[None, :, :]) ** 2).sum(axis=2) / 0.01**2
        r, c = np.nonzero(d2 <= 7.81)
        size, cost = check_sparse(r, c, d2[r, c], d2.shape,
                                  *agrimot.sparse_assignment(r, c, d2[r, c], d2.shape))
        expected_size, expected_cost = dense_reference(r, c, d2[r, c], d2.shape)
        assert size == expected_size
        assert abs(cost - expected_cost) <= 1e-9 * n


def test_sparse_maximize_is_the_negated_problem():
    rng = np.random.default_rng(15)
    for _ in range(200):
        shape = random_shape(rng, 12)
        r, c, costs = random_sparse(rng, *shape, density=0.4, low=-5.0, high=5.0)
        costs[rng.random(costs.size) < 0.1] = -np.inf
        got = check_sparse(r, c, -costs, shape,
                           *agrimot.sparse_assignment(r, c, costs, shape, maximize=True))
        expected = dense_reference(r, c, -costs, shape)
        assert got[0] == expected[0]
        assert abs(got[1] - expected[1]) <= 1e-9 * max(1, got[0])
    with pytest.raises(agrimot.InvalidArgument, match=r"costs\[0\] is \+inf"):
        agrimot.sparse_assignment([0], [0], [np.inf], (1, 1), maximize=True)


def test_scipy_sparse_matrices_their_explicit_entries_being_the_allowed_pairs():
    rng = np.random.default_rng(16)
    for _ in range(50):
        shape = random_shape(rng, 15)
        r, c, costs = random_sparse(rng, *shape, density=0.3, low=-2.0, high=2.0)
        costs[: costs.size // 4] = 0.0  # explicit zeros: allowed pairs of cost 0
        expected = dense_reference(r, c, costs, shape)
        coo = scipy.sparse.coo_matrix((costs, (r, c)), shape=shape)
        for matrix in (coo, coo.tocsr(), coo.tocsc(), scipy.sparse.coo_array(coo),
                       scipy.sparse.csr_array(coo), coo.tolil()):
            got = check_sparse(r, c, costs, shape, *agrimot.sparse_assignment(matrix))
            assert got[0] == expected[0]
            assert abs(got[1] - expected[1]) <= 1e-9 * max(1, got[0])
    duplicated = scipy.sparse.coo_matrix(([1.0, 2.0], ([0, 0], [1, 1])), shape=(2, 2))
    with pytest.raises(agrimot.InvalidArgument, match=r"pair \(0, 1\) is listed twice"):
        agrimot.sparse_assignment(duplicated)
    with pytest.raises(TypeError, match="linear_sum_assignment"):
        agrimot.sparse_assignment(np.ones((2, 2)))


def test_sparse_index_and_cost_dtypes():
    r, c, costs = np.array([0, 0, 1]), np.array([0, 1, 0]), np.array([1.0, 2.0, 5.0])
    for index in (np.int8, np.int32, np.uint16, np.uint64, np.int64):
        for cost_dtype in (np.float32, np.int16, np.float64, np.uint8):
            row_ind, col_ind = agrimot.sparse_assignment(r.astype(index), c.astype(index),
                                                         costs.astype(cost_dtype), (3, 2))
            # (0, 1) and (1, 0), 2 + 5: the only matching of two pairs.
            assert row_ind.tolist() == [0, 1] and col_ind.tolist() == [1, 0]
    # Strided and reversed views of the same pairs, listed in the opposite order.
    wide = np.zeros((3, 2))
    wide[:, 0] = costs[::-1]
    row_ind, col_ind = agrimot.sparse_assignment(r[::-1], np.repeat(c, 2)[::-2], wide[:, 0],
                                                 (3, 2))
    assert row_ind.tolist() == [0, 1] and col_ind.tolist() == [1, 0]
    row_ind, col_ind = agrimot.sparse_assignment([], [], [], (4, 4))
    assert row_ind.dtype == col_ind.dtype == np.int64 and row_ind.size == 0
    row_ind, col_ind = agrimot.sparse_assignment(r, c, costs, np.array([3, 2]))
    assert col_ind.tolist() == [1, 0]


def test_sparse_shape_far_beyond_the_pairs():
    # Two billion rows and columns named by four pairs: work and memory follow the pairs.
    big = 2**31 - 1
    r = np.array([big - 1, 7, 7, 123456789])
    c = np.array([5, 5, big - 1, 0])
    costs = np.array([1.0, 3.0, 2.0, 4.0])
    row_ind, col_ind = agrimot.sparse_assignment(r, c, costs, (big, big))
    # Rows 7, 123456789 and big - 1 can all be matched: 7 -> big - 1, 123456789 -> 0, big - 1 -> 5.
    assert row_ind.tolist() == [7, 123456789, big - 1]
    assert col_ind.tolist() == [big - 1, 0, 5]
    with pytest.raises(agrimot.InvalidArgument, match="listed twice"):
        agrimot.sparse_assignment([big - 1, big - 1], [3, 3], [1.0, np.inf], (big, big))


@pytest.mark.parametrize(
    "args, error, message",
    [(([0, 1], [0], [1.0, 2.0], (2, 2)), agrimot.InvalidArgument, "same length"),
     (([0, 2], [0, 1], [1.0, 2.0], (2, 2)), agrimot.InvalidArgument, r"rows\[1\] = 2 is outside"),
     (([0, 1], [0, -1], [1.0, 2.0], (2, 2)), agrimot.InvalidArgument, r"cols\[1\] = -1 is outside"),
     (([0, 1, 0], [0, 1, 0], [1.0, 2.0, 3.0], (2, 2)), agrimot.InvalidArgument, "listed twice"),
     (([0, 1, 0], [0, 1, 0], [1.0, 2.0, np.inf], (2, 2)), agrimot.InvalidArgument, "listed twice"),
     (([0], [0], [1.0], (-1, 2)), agrimot.InvalidArgument, "negative"),
     (([0], [0], [1.0], (2, -2**70)), agrimot.InvalidArgument, "negative"),
     (([0], [0], [1.0], (2**31, 2)), agrimot.InvalidArgument, "exceeds"),
     (([0], [0], [1.0], (2, 2, 2)), agrimot.InvalidArgument, "pair"),
     (([0], [0], [1.0], 2), TypeError, "pair"),
     (([0], [0], [1.0], (2.0, 2)), TypeError, "integer"),
     (([0.0], [0], [1.0], (2, 2)), TypeError, "integers"),
     (([True], [0], [1.0], (2, 2)), TypeError, "integers"),
     (([[0]], [[0]], [[1.0]], (2, 2)), agrimot.InvalidArgument, "1-D"),
     (([0], [0], [np.nan], (2, 2)), agrimot.InvalidArgument, "NaN"),
     (([0], [0], [-np.inf], (2, 2)), agrimot.InvalidArgument, "-inf"),
     (([0], [0], [1e301], (2, 2)), agrimot.InvalidArgument, "1e300"),
     (([0], [0], np.array([1j]), (2, 2)), TypeError, "real numbers"),
     (([0], [0], [1j], (2, 2)), TypeError, "complex"),
     (([0], [0], [1.0]), TypeError, "scipy.sparse"),
     ((np.array([0], np.uint64), [2**63], [1.0], (2, 2)), None, None)])
def test_sparse_bad_input_raises(args, error, message):
    if error is None:  # uint64 indices beyond int64 are out of range, not wrapped around
        with pytest.raises(agrimot.InvalidArgument, match="9223372036854775808 is outside"):
            agrimot.sparse_assignment(np.asarray(args[0]), np.array(args[1], np.uint64),
                                      *args[2:])
        return
    with pytest.raises(error, match=message):
        agrimot.sparse_assignment(*args)


def test_sparse_huge_inputs_raise_instead_of_crashing():
    def claims(dtype):
        """A 1-D view claiming 2**40 items of one."""
        return np.lib.stride_tricks.as_strided(np.zeros(1, dtype), shape=(2**40,), strides=(0,))

    with pytest.raises(MemoryError):
        agrimot.sparse_assignment(claims(np.int64), claims(np.int64), claims(np.float64), (2, 2))
    with pytest.raises(MemoryError):
        agrimot.sparse_assignment(claims(np.int32), claims(np.uint8), claims(np.float32), (2, 2))
    one = np.zeros(1, np.int64)
    with pytest.raises(agrimot.InvalidArgument, match="same length"):
        agrimot.sparse_assignment(claims(np.int64), one, one, (2, 2))
