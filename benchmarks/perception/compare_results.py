"""Compares two agrimot-experiment results folders number by number: for results.json, each key
whose values differ and the largest difference; for the world models (world_models/*/*/*.json),
how many numbers differ by more than 1e-9 and the largest difference. Anything else that differs
(a string, a list's length, a file present on one side only) is reported and fails.

    python3 compare_results.py OLD_FOLDER NEW_FOLDER
"""

import json
import pathlib
import sys


def walk(a, b, path, out):
    """Appends (path, |a - b|) for each number of a that differs from b's."""
    if isinstance(a, dict) and isinstance(b, dict) and a.keys() == b.keys():
        for k in a:
            walk(a[k], b[k], f"{path}/{k}", out)
    elif isinstance(a, list) and isinstance(b, list) and len(a) == len(b):
        for x, y in zip(a, b):
            walk(x, y, path, out)
    elif (isinstance(a, (int, float)) and isinstance(b, (int, float))
          and not isinstance(a, bool) and not isinstance(b, bool)):
        if a != b:
            out.append((path, abs(a - b)))
    elif a != b:
        raise SystemExit(f"{path}: {a!r} against {b!r}")


def count_numbers(a):
    """The numbers in a JSON value."""
    if isinstance(a, dict):
        return sum(count_numbers(v) for v in a.values())
    if isinstance(a, list):
        return sum(count_numbers(v) for v in a)
    return int(isinstance(a, (int, float)) and not isinstance(a, bool))


def main(old_dir, new_dir):
    old_dir, new_dir = pathlib.Path(old_dir), pathlib.Path(new_dir)
    diffs = []
    walk(json.loads((old_dir / "results.json").read_text()),
         json.loads((new_dir / "results.json").read_text()), "", diffs)
    by_key = {}
    for path, d in diffs:
        key = path.rsplit("/", 1)[-1]
        by_key[key] = max(by_key.get(key, 0.0), d)
    print("results.json:", ", ".join(f"{k} by at most {v:.3g}" for k, v in sorted(by_key.items()))
          or "identical")
    old_models = sorted(p.relative_to(old_dir) for p in old_dir.glob("world_models/*/*/*.json"))
    new_models = sorted(p.relative_to(new_dir) for p in new_dir.glob("world_models/*/*/*.json"))
    if old_models != new_models:
        raise SystemExit("the two folders hold different world models")
    numbers, moved, largest = 0, 0, 0.0
    for rel in old_models:
        model_diffs = []
        a = json.loads((old_dir / rel).read_text())
        walk(a, json.loads((new_dir / rel).read_text()), str(rel), model_diffs)
        numbers += count_numbers(a)
        moved += sum(d > 1e-9 for _, d in model_diffs)
        largest = max([largest] + [d for _, d in model_diffs])
    print(f"world models: {len(old_models)} files, {numbers} numbers, {moved} differ by "
          f"more than 1e-9, at most {largest:.3g}")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
