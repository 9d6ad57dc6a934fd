#!/usr/bin/python3
"""Where a collapse still moves after its front has stopped (docs/validation.md section 8, "The
creep"): for each CSV snapshot of a run (`--set 'output.formats=["csv"]'`), the time in units of
tau_c = sqrt(h0 / g) (h0: the first body's height), the kinetic energy of the first phase as a share
of the largest among the snapshots, the share of it within two spacings of the local surface, and,
for the particles faster than SPEED: how many, their extent along x, the deepest of them below the
surface of its column (columns 5 spacings wide) and the largest p' among them.

Needs numpy: Debian's /usr/bin/python3 with python3-numpy.
Usage: scripts/moving_layer.py OUT [SPEED]  (SPEED in m/s, default 0.05)
"""
import csv
import json
import math
import os
import sys

import numpy as np


def main():
    out = sys.argv[1]
    speed = float(sys.argv[2]) if len(sys.argv) > 2 else 0.05
    scene = json.load(open(os.path.join(out, "resolved_scene.json")))
    dl, interval = scene["particle_spacing"], scene["output"]["interval"]
    phase = scene["phases"][0]["name"]
    body = scene["bodies"][0]
    h0 = body["max"][1] - body["min"][1]
    tau_c = math.sqrt(h0 / math.hypot(*scene["gravity"]))
    folder = os.path.join(out, "snapshots")
    snaps = sorted(f for f in os.listdir(folder) if f.endswith(".csv")) if os.path.isdir(folder) else []
    if not snaps:
        sys.exit(f"{folder}: no CSV snapshot; run with --set 'output.formats=[\"csv\"]'")
    frames = []
    for name in snaps:
        rows = [r for r in csv.DictReader(open(os.path.join(folder, name))) if r["phase"] == phase]
        if not rows:
            continue

        def col(key):
            return np.array([float(r[key]) for r in rows])

        x, y, vx, vy, p_eff = col("x"), col("y"), col("vx"), col("vy"), col("effective_pressure")
        column = np.floor(x / (5 * dl)).astype(int)
        top = {c: y[column == c].max() for c in np.unique(column)}
        depth = np.array([top[c] for c in column]) - y
        frames.append((int(name.split("_")[-1].split(".")[0]) * interval, vx ** 2 + vy ** 2, x, depth, p_eff))
    largest = max(v2.sum() for _, v2, _, _, _ in frames) or 1.0
    print(f"{out}: tau_c = {tau_c:.4f} s, moving: faster than {speed} m/s")
    print("      T   KE/max  near surface  moving  x from - to [m]  deepest [dl]  largest p' [Pa]")
    for t, v2, x, depth, p_eff in frames:
        ke = v2.sum()
        near = v2[depth <= 2 * dl].sum() / ke if ke > 0 else float("nan")
        m = v2 > speed * speed
        extent = f"{x[m].min():.3f} - {x[m].max():.3f}" if m.any() else "       -       "
        deepest = f"{depth[m].max() / dl:8.1f}" if m.any() else "       -"
        p_max = f"{p_eff[m].max():10.1f}" if m.any() else "         -"
        print(f"  {t / tau_c:5.2f}  {ke / largest:7.4f}  {near:12.3f}  {m.sum():6d}  {extent}  {deepest}      {p_max}")


if __name__ == "__main__":
    sys.exit(main())
