"""Compares two agrimot_fit_dump outputs (the same mode, two builds): per set and preset, the fits
whose status differs, those whose centre (or lifted position) moved by more than 1e-9 m, the
largest move, and the mean iterations of each.

    python3 compare_fit_dumps.py OLD.txt NEW.txt
"""

import math
import sys


def read(path):
    rows = {}
    with open(path, encoding="utf-8") as f:
        for line in f:
            name, preset, item, status, iterations, x, y, z, _ = line.split()
            rows[(name, preset, item)] = (int(status), int(iterations), float(x), float(y),
                                          float(z))
    return rows


def main(old_path, new_path):
    old, new = read(old_path), read(new_path)
    if old.keys() != new.keys():
        sys.exit("the two dumps list different fits")
    groups = sorted({key[:2] for key in old})
    for group in groups:
        keys = [key for key in old if key[:2] == group]
        status = sum(old[k][0] != new[k][0] for k in keys)
        moves = [math.dist(old[k][2:], new[k][2:]) for k in keys]
        moved = sum(m > 1e-9 for m in moves)
        it_old = sum(old[k][1] for k in keys) / len(keys)
        it_new = sum(new[k][1] for k in keys) / len(keys)
        print(f"{group[0]} preset {group[1]}: {len(keys)} fits, {status} statuses differ, "
              f"{moved} moved by more than 1e-9 m, at most {max(moves):.3g} m; "
              f"iterations {it_old:.1f} -> {it_new:.1f}")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
