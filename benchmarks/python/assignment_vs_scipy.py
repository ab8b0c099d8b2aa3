#!/usr/bin/python3
"""Times agrimot.linear_sum_assignment and agrimot.sparse_assignment against
scipy.optimize.linear_sum_assignment on the very same matrices, called from Python.

    PYTHONPATH=BUILD/python /usr/bin/python3 benchmarks/python/assignment_vs_scipy.py \
        [--filter REGEX] [--repetitions N] [--min-time SECONDS]

BUILD is a Release build of the package (cmake -DCMAKE_BUILD_TYPE=Release
-DAGRIMOT_BUILD_TESTS=OFF -DAGRIMOT_BUILD_EXAMPLES=OFF, then `ninja agrimot_python`). Each case
holds a few instances of one kind of matrix, made here with numpy; both callees get the same
float64 arrays, so our time includes everything a Python caller pays: the call, the checks and
conversions, the solve, the result arrays. A sample is the process CPU time per instance
(time.process_time, robust to other load on a shared host) of passes over the instances until
--min-time has gone by; the two callees alternate, sample by sample, so a change of the host's
speed falls on both; each reports the median of its samples. The gated case is the 1,000-fruit
scene of benchmarks/assign/assign_bench.cpp (gated_scene): our sparse entry point gets its
allowed pairs (extracted before timing, as the tracker gates before it builds a problem), SciPy
its dense form with 1e6 for the forbidden pairs, as benchmarks/peers/scipy_lsa.py does (1e6 is
more than any total of allowed pairs, at most 7.81 each, so SciPy uses a 1e6 pair only where no
complete assignment exists). |d cost| is the largest difference of the two total costs over the
case's instances (over allowed pairs only for the gated cases). The gated scenes have fruit with no
detection inside their gate, so their dense form with +inf has no complete assignment:
linear_sum_assignment raises "cost matrix is infeasible" on it, as SciPy does, and is not timed
on them.
"""

import argparse
import os
import platform
import re
import statistics
import sys
import time

import numpy as np
import scipy
import scipy.sparse
from scipy.optimize import linear_sum_assignment as scipy_lsa

import agrimot

FORBIDDEN_STAND_IN = 1e6
GATE = 7.81  # the chi-square 95 % quantile for 3 degrees of freedom


def uniform(rows, cols, count, seed):
    """`count` matrices of uniform [0, 1) costs."""
    rng = np.random.default_rng(seed)
    return [rng.random((rows, cols)) for _ in range(count)]


def gated_scene(n, seed):
    """n fruit uniform in a 0.4 x 0.4 x 1.5 m volume, detections = fruit + N(0, (1 cm)^2) per axis
    in shuffled order; cost = squared Mahalanobis distance with sigma = 1 cm, +inf above the gate.
    The scene of assign_bench.cpp's gated_scene, drawn by numpy."""
    rng = np.random.default_rng(seed)
    fruit = rng.random((n, 3)) * np.array([0.4, 0.4, 1.5])
    detections = fruit + rng.normal(0.0, 0.01, size=(n, 3))
    detections = detections[rng.permutation(n)]
    d2 = ((fruit[:, None, :] - detections[None, :, :]) ** 2).sum(axis=2) / 0.01**2
    return np.where(d2 > GATE, np.inf, d2)


def allowed_pairs(m):
    """(rows, cols, costs, shape) of the finite entries of m."""
    r, c = np.nonzero(np.isfinite(m))
    return r, c, m[r, c], m.shape


def csr_of(m):
    """The finite entries of m as a scipy.sparse CSR matrix."""
    r, c, costs, shape = allowed_pairs(m)
    return scipy.sparse.csr_matrix((costs, (r, c)), shape=shape)


def total(m, row_ind, col_ind):
    """The cost of an assignment over its allowed (finite, below the stand-in) pairs."""
    picked = m[row_ind, col_ind]
    return float(picked[picked < FORBIDDEN_STAND_IN].sum())


class Case:
    """One row of the table: our call and SciPy's on each instance, and the goal ratio."""

    def __init__(self, name, instances, ours, theirs, goal):
        """instances: (our argument tuple, SciPy's matrix, the dense matrix with +inf) each."""
        self.name = name
        self.instances = instances
        self.ours = ours
        self.theirs = theirs
        self.goal = goal  # ("<=", bound on ours / scipy), (">=", bound on the speed-up) or None

    def gap(self):
        """The largest difference of the two callees' total costs over the instances."""
        worst = 0.0
        for ours_args, theirs_matrix, dense in self.instances:
            a = total(dense, *self.ours(*ours_args))
            b = total(np.where(np.isinf(dense), FORBIDDEN_STAND_IN, dense),
                      *self.theirs(theirs_matrix))
            worst = max(worst, abs(a - b))
        return worst


def dense_case(name, matrices, goal):
    """A case of dense matrices, handed to both callees as they are."""
    return Case(name, [((m,), m, m) for m in matrices], agrimot.linear_sum_assignment, scipy_lsa,
                goal)


def all_cases():
    """The rows: the C++ benchmark's dense sizes, its two rectangles and its gated scene."""
    cases = []
    for n in (8, 16, 32, 64, 128, 256, 512, 1024, 2048):
        count = max(3, min(64, 2048 // n))
        cases.append(dense_case(f"dense/{n}", uniform(n, n, count, n), ("<=", 0.7) if n >= 64
                                else None))
    cases.append(dense_case("rect/100x300", uniform(100, 300, 16, 1), ("<=", 0.7)))
    cases.append(dense_case("rect/300x100", uniform(300, 100, 16, 2), ("<=", 0.7)))
    scenes = [gated_scene(1000, 1000 * 1000 + k) for k in range(3)]
    stand_ins = [np.where(np.isinf(m), FORBIDDEN_STAND_IN, m) for m in scenes]
    cases.append(Case("sparse_gated/1000",
                      [(allowed_pairs(m), s, m) for m, s in zip(scenes, stand_ins)],
                      agrimot.sparse_assignment, scipy_lsa, (">=", 20.0)))
    cases.append(Case("csr_gated/1000",
                      [((csr_of(m),), s, m) for m, s in zip(scenes, stand_ins)],
                      agrimot.sparse_assignment, scipy_lsa, None))
    return cases


def sample(function, arguments, min_time):
    """CPU seconds per call of function over the argument tuples, passes repeated for min_time."""
    calls = 0
    start = time.process_time()
    while True:
        for args in arguments:
            function(*args)
        calls += len(arguments)
        elapsed = time.process_time() - start
        if elapsed >= min_time:
            return elapsed / calls


def measure(case, repetitions, min_time):
    """Medians of alternated samples: (ours, SciPy) in seconds per instance."""
    ours_args = [instance[0] for instance in case.instances]
    theirs_args = [(instance[1],) for instance in case.instances]
    sample(case.ours, ours_args, 0.0)  # warm-up
    sample(case.theirs, theirs_args, 0.0)
    ours, theirs = [], []
    for _ in range(repetitions):
        ours.append(sample(case.ours, ours_args, min_time))
        theirs.append(sample(case.theirs, theirs_args, min_time))
    return statistics.median(ours), statistics.median(theirs)


def machine():
    """The processor's name and the CPU count, for the table's header."""
    model = platform.processor() or platform.machine()
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    model = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    return f"{model}, {os.cpu_count()} CPUs"


def main():
    """Prints the table; exits 1 when a goal is not met."""
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--filter", default=".*", help="regex on case names (e.g. 'dense|rect')")
    parser.add_argument("--repetitions", type=int, default=7)
    parser.add_argument("--min-time", type=float, default=0.1,
                        help="CPU seconds per sample (default 0.1)")
    args = parser.parse_args()

    print(f"# {machine()}; Python {platform.python_version()}, numpy {np.__version__}, "
          f"SciPy {scipy.__version__}, agrimot {agrimot.__version__} "
          f"({os.path.dirname(agrimot.__file__)})")
    print(f"# CPU time per instance, median of {args.repetitions} alternated samples of "
          f">= {args.min_time} s")
    print(f"{'case':<20}{'n':>4}{'ours [us]':>13}{'scipy [us]':>13}{'ours/scipy':>12}"
          f"{'speed-up':>10}{'|d cost|':>10}  goal", flush=True)
    missed = 0
    for case in all_cases():
        if not re.search(args.filter, case.name):
            continue
        ours, theirs = measure(case, args.repetitions, args.min_time)
        ratio = ours / theirs
        verdict = ""
        if case.goal is not None:
            kind, bound = case.goal
            met = ratio <= bound if kind == "<=" else 1.0 / ratio >= bound
            missed += not met
            verdict = (f"ours/scipy <= {bound}" if kind == "<=" else f"speed-up >= {bound:g}") + \
                (": met" if met else ": NOT MET")
        print(f"{case.name:<20}{len(case.instances):>4}{ours * 1e6:>13.1f}{theirs * 1e6:>13.1f}"
              f"{ratio:>12.3f}{1.0 / ratio:>10.1f}{case.gap():>10.1e}  {verdict}", flush=True)
    return 1 if missed else 0


if __name__ == "__main__":
    sys.exit(main())
