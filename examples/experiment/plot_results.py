#!/usr/bin/env python3
"""Figures of an agrimot-experiment results folder, written to <results>/figures/.

Usage: python3 plot_results.py RESULTS_DIR

Reads results.json and figure8_<plant>.json only. Draws Figure 7 (detection precision and recall
per height step), HOTA/DetA/AssA and MAPE per height step for every tracker configuration, and a
front view of one plant's world model over its merged cloud (as the paper's Figure 8).
"""
import glob
import json
import os
import sys

import matplotlib
import numpy

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Circle  # noqa: E402


def series(rows, key, **match):
    """(height steps, values) of the rows whose fields equal `match`, None as NaN."""
    picked = [r for r in rows if all(r[k] == v for k, v in match.items())]
    picked.sort(key=lambda r: r["height_step"])
    values = [float("nan") if r[key] is None else r[key] for r in picked]
    return [r["height_step"] for r in picked], values


def configurations(rows):
    seen = []
    for r in rows:
        c = (r["preset"], r["confidence"], r["n_init"])
        if c not in seen:
            seen.append(c)
    return seen


def label(config):
    preset, confidence, n_init = config
    return f"{preset}, conf {confidence:g}, n_init {n_init}"


def style(config):
    preset, confidence, n_init = config
    return {
        "linestyle": "-" if preset == "paper" else "--",
        "marker": "o" if n_init == 0 else "s",
        "color": {0.5: "tab:blue", 0.7: "tab:orange"}.get(confidence, "tab:green"),
        "alpha": 1.0 if n_init == 0 else 0.7,
    }


def figure7(results, out):
    rows = results["figure7"]
    fig, ax = plt.subplots(figsize=(6, 4))
    for confidence in sorted({r["confidence"] for r in rows}):
        for key, marker in (("precision", "o"), ("recall", "s")):
            x, y = series(rows, key, confidence=confidence)
            ax.plot(x, y, marker=marker, label=f"{key}, conf {confidence:g}")
    ax.set_xlabel("height step")
    ax.set_ylabel("value")
    ax.set_ylim(0, 1.05)
    ax.set_title("Detection precision and recall (IoU 0.5)")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "figure7_precision_recall.png"), dpi=150)
    plt.close(fig)


def per_configuration(results, keys, title, file_name, out):
    rows = results["table3"]
    fig, axes = plt.subplots(1, len(keys), figsize=(5 * len(keys), 4), squeeze=False)
    for ax, key in zip(axes[0], keys):
        for config in configurations(rows):
            preset, confidence, n_init = config
            x, y = series(rows, key, preset=preset, confidence=confidence, n_init=n_init)
            ax.plot(x, y, label=label(config), **style(config))
        ax.set_xlabel("height step (cumulative)")
        ax.set_ylabel(key + (" (%)" if key != "LocErr_mm" else ""))
        ax.set_title(key)
        ax.grid(True, alpha=0.3)
    axes[0][-1].legend(fontsize=7)
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(os.path.join(out, file_name), dpi=150)
    plt.close(fig)


def figure8(path, out):
    with open(path) as f:
        data = json.load(f)
    runs = data["runs"]
    if not runs:
        return
    fig, axes = plt.subplots(1, len(runs), figsize=(6 * len(runs), 7), squeeze=False)
    # One array, not lists: matplotlib converts a list of 10^5 floats element by element.
    points = numpy.asarray(data["points_xz"], dtype=float).reshape(-1, 2)
    for ax, run in zip(axes[0], runs):
        ax.scatter(points[:, 0], points[:, 1], s=0.2, c="0.6", linewidths=0)
        for t in run["tracks"]:
            colour = "red" if t["false_positive"] else "tab:blue"
            ax.add_patch(Circle((t["x"], t["z"]), t["radius"], fill=False, color=colour, lw=1.5))
        for m in run["misses"]:
            ax.add_patch(
                Circle((m["x"], m["z"]), m["radius"], fill=False, color="gold", lw=1.5, ls="--"))
        fp = sum(t["false_positive"] for t in run["tracks"])
        ax.set_title(f"{run['preset']}, conf {run['confidence']:g}, n_init {run['n_init']}\n"
                     f"{len(run['tracks'])} tracks, {fp} false positives (red),\n"
                     f"{len(run['misses'])} missed fruits (yellow)", fontsize=9)
        ax.set_xlabel("x (m)")
        ax.set_ylabel("z (m)")
        ax.set_aspect("equal")
    fig.suptitle(f"World model of {data['plant']} over its merged cloud (front view)")
    fig.tight_layout()
    name = os.path.splitext(os.path.basename(path))[0]
    fig.savefig(os.path.join(out, name + ".png"), dpi=150)
    plt.close(fig)


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    results_dir = sys.argv[1]
    with open(os.path.join(results_dir, "results.json")) as f:
        results = json.load(f)
    out = os.path.join(results_dir, "figures")
    os.makedirs(out, exist_ok=True)
    figure7(results, out)
    per_configuration(results, ["HOTA", "DetA", "AssA"], "Tracking per height step",
                      "tracking_hota_deta_assa.png", out)
    per_configuration(results, ["MAPE", "LocErr_mm"], "Counting and localisation per height step",
                      "counting_mape.png", out)
    for path in sorted(glob.glob(os.path.join(results_dir, "figure8_*.json"))):
        figure8(path, out)
    print(f"figures written to {out}")


if __name__ == "__main__":
    main()
