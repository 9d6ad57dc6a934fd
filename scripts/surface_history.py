#!/usr/bin/env python3
"""The free surface of a collapse run over time (docs/validation.md section 8, "The smoothed
surface"): per output of OUT/profiles/, the flat-top extent (the farthest column within 5 % of the
highest, from output.front.origin, in l0) of the column tops h and of h_smooth, and the deepest
one-column tooth of h (a column above or below both neighbours, in spacings); then the largest
change of each extent between two consecutive outputs from T >= T_MIN on, in spacings.
Any python3; usage: surface_history.py OUT [T_MIN] [EVERY]   (T_MIN default 0, EVERY default 5)
"""
import csv
import json
import os
import sys


def flat_extent(rows, key):
    top = max(r[key] for r in rows)
    return max(r["x"] for r in rows if r[key] >= 0.95 * top)


def deepest_tooth(h):
    worst = 0.0
    for k in range(1, len(h) - 1):
        a, b = h[k] - h[k - 1], h[k] - h[k + 1]
        if a * b > 0:
            worst = max(worst, min(abs(a), abs(b)))
    return worst


def main():
    out = sys.argv[1]
    t_min = float(sys.argv[2]) if len(sys.argv) > 2 else 0.0
    every = int(sys.argv[3]) if len(sys.argv) > 3 else 5
    scene = json.load(open(os.path.join(out, "resolved_scene.json")))
    front = scene["output"]["front"]
    l0, dl, origin = front["l0"], scene["particle_spacing"], front["origin"]
    index = list(csv.DictReader(open(os.path.join(out, "profiles", "index.csv"))))
    previous, change = None, {"h": 0.0, "h_smooth": 0.0}
    print("     T   flat-top h [l0]  flat-top h_smooth [l0]  deepest tooth of h [dl]")
    for k, entry in enumerate(index):
        rows = [{c: float(v) for c, v in r.items()}
                for r in csv.DictReader(open(os.path.join(out, "profiles", entry["file"])))]
        rows.sort(key=lambda r: r["x"])
        if not rows or "h_smooth" not in rows[0]:
            sys.exit(f"{entry['file']}: no h_smooth column (a run of an older wcmps)")
        T = float(entry["T"])
        extent = {key: flat_extent(rows, key) - origin for key in ("h", "h_smooth")}
        if k % every == 0 or k == len(index) - 1:
            tooth = deepest_tooth([r["h"] for r in rows]) / dl
            print(f"{T:6.2f}  {extent['h'] / l0:15.3f}  {extent['h_smooth'] / l0:22.3f}  {tooth:23.2f}")
        if T >= t_min:
            if previous is not None:
                for key in change:
                    change[key] = max(change[key], abs(extent[key] - previous[key]) / dl)
            previous = extent
    print(f"largest change of the flat-top extent between outputs from T = {t_min:g}: "
          f"h {change['h']:.1f} dl, h_smooth {change['h_smooth']:.1f} dl")


if __name__ == "__main__":
    sys.exit(main())
