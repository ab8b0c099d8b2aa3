#!/usr/bin/env python3
"""Lift time per frame against masked points and against detections per frame, log-log.

Reads the JSON of agrimot_perception_bench (BM_LiftScaling cases) and writes the figure:

    build/bench/bin/agrimot_perception_bench --benchmark_filter=BM_LiftScaling \\
        --benchmark_out=scaling.json --benchmark_out_format=json
    /usr/bin/python3 benchmarks/perception/plot_scaling.py scaling.json docs/perception_scaling.svg
"""
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

PRESETS = {0: "paper", 1: "recommended"}


def cases(path):
    """(preset, discs, radius, points, detections, cpu µs) of each BM_LiftScaling case."""
    with open(path, encoding="utf-8") as f:
        data = json.load(f)
    out = []
    for b in data["benchmarks"]:
        if not b["name"].startswith("BM_LiftScaling/") or b.get("run_type") == "aggregate":
            continue
        args = dict(part.split(":") for part in b["name"].split("/")[1:])
        scale = {"ns": 1e-3, "us": 1.0, "ms": 1e3}[b["time_unit"]]
        out.append((int(args["preset"]), int(args["discs"]), int(args["radius"]), b["points"],
                    b["detections"], b["cpu_time"] * scale))
    return out


def main():
    rows = cases(sys.argv[1])
    fig, (by_points, by_detections) = plt.subplots(1, 2, figsize=(9, 3.8))
    for preset, name in PRESETS.items():
        pts = sorted((r[3], r[5]) for r in rows if r[0] == preset and r[1] == 20)
        det = sorted((r[4], r[5]) for r in rows if r[0] == preset and r[2] == 32)
        by_points.plot([p for p, _ in pts], [t for _, t in pts], "o-", label=name)
        by_detections.plot([d for d, _ in det], [t for _, t in det], "o-", label=name)
    by_points.set_xlabel("masked points per frame (20 discs)")
    by_detections.set_xlabel("detections per frame (discs of radius 32 px)")
    for ax in (by_points, by_detections):
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_ylabel("lift, CPU µs per frame")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend()
    fig.suptitle("lift on the 3840 × 2160 tomato-plant depth image, one core")
    fig.tight_layout()
    fig.savefig(sys.argv[2])


if __name__ == "__main__":
    main()
