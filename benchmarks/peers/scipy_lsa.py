#!/usr/bin/python3
"""Compares agrimot's solve_assignment with scipy.optimize.linear_sum_assignment on identical
matrices and prints ours / SciPy per case.

    /usr/bin/python3 benchmarks/peers/scipy_lsa.py BUILD/bin/agrimot_assign_bench \
        [--filter REGEX] [--repetitions N] [--workdir DIR]

Run it with Debian's python3-scipy (/usr/bin/python3). The benchmark binary writes every case's
matrices with --dump_dir (float64, so SciPy sees the very same bits), then runs its own timings;
this script times SciPy on the dumped matrices. Both sides report process CPU time per instance
(the median over repetitions), which is robust to other load on the machine. In gated scenes SciPy
gets 1e6 where we have +inf: 1e6 exceeds any finite total there (at most 7.81 per pair), so its
optimum uses a 1e6 pair only where no complete assignment exists. For the smallest sizes SciPy's
time is dominated by the cost of a Python call.
"""

import argparse
import json
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np
from scipy.optimize import linear_sum_assignment

FORBIDDEN_STAND_IN = 1e6


def load_case(path):
    """Instances (k x rows x cols float64) and our total_cost of each."""
    with open(path, "rb") as f:
        count, rows, cols = (int(x) for x in np.fromfile(f, dtype="<i8", count=3))
        matrices = np.fromfile(f, dtype="<f8", count=count * rows * cols)
        totals = np.fromfile(f, dtype="<f8", count=count)
    return matrices.reshape(count, rows, cols), totals


def scipy_seconds(instances, repetitions):
    """Median over repetitions of the CPU seconds per instance, after one warm-up pass."""
    for m in instances:
        linear_sum_assignment(m)
    samples = []
    for _ in range(repetitions):
        loops = 0
        start = time.process_time()
        while True:
            for m in instances:
                linear_sum_assignment(m)
            loops += 1
            elapsed = time.process_time() - start
            if elapsed > 0.1:
                break
        samples.append(elapsed / (loops * len(instances)))
    return statistics.median(samples)


def scipy_total(m):
    """SciPy's assignment cost over allowed pairs, and how many forbidden pairs it used."""
    rows, cols = linear_sum_assignment(m)
    picked = m[rows, cols]
    allowed = picked < FORBIDDEN_STAND_IN
    return float(picked[allowed].sum()), int((~allowed).sum())


def our_seconds(bench, name, repetitions, out_json):
    """Median CPU seconds per instance of one benchmark."""
    subprocess.run(
        [bench, f"--benchmark_filter=^{re.escape(name)}$",
         f"--benchmark_repetitions={repetitions}", "--benchmark_report_aggregates_only=true",
         f"--benchmark_out={out_json}", "--benchmark_out_format=json"],
        check=True, stdout=subprocess.DEVNULL)
    scale = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}
    with open(out_json) as f:
        runs = json.load(f)["benchmarks"]
    for run in runs:
        if run.get("aggregate_name") == "median":
            return run["cpu_time"] * scale[run["time_unit"]] / run["instances"]
    raise RuntimeError(f"no timing for {name}")


def case_names(bench, pattern):
    """Benchmark names matching the pattern, in the binary's order."""
    listed = subprocess.run([bench, f"--benchmark_filter={pattern}", "--benchmark_list_tests"],
                            check=True, capture_output=True, text=True).stdout
    return listed.split()


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("bench", help="path to agrimot_assign_bench")
    parser.add_argument("--filter", default=".*", help="regex on case names (e.g. 'dense|rect')")
    parser.add_argument("--repetitions", type=int, default=5)
    parser.add_argument("--workdir", help="where the matrices go (default: a temporary folder)")
    args = parser.parse_args()

    with tempfile.TemporaryDirectory() as tmp:
        workdir = args.workdir or tmp
        os.makedirs(workdir, exist_ok=True)
        subprocess.run([args.bench, f"--dump_dir={workdir}"], check=True)
        print(f"{'case':<22}{'n':>4}{'ours [us]':>13}{'scipy [us]':>13}{'ours/scipy':>12}"
              f"{'|d cost|':>11}", flush=True)
        # Each case runs ours then SciPy back to back, so both see the same load.
        for name in case_names(args.bench, args.filter):
            case = name[len("sparse_"):] if name.startswith("sparse_") else name
            instances, our_totals = load_case(os.path.join(workdir, case.replace("/", "_") + ".bin"))
            ours = our_seconds(args.bench, name, args.repetitions,
                               os.path.join(workdir, "ours.json"))
            stand_in = np.where(np.isinf(instances), FORBIDDEN_STAND_IN, instances)
            theirs = scipy_seconds(stand_in, args.repetitions)
            gap = max(abs(scipy_total(m)[0] - total) for m, total in zip(stand_in, our_totals))
            print(f"{name:<22}{len(instances):>4}{ours * 1e6:>13.1f}{theirs * 1e6:>13.1f}"
                  f"{ours / theirs:>12.3f}{gap:>11.1e}", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
