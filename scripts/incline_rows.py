#!/usr/bin/python3
"""Row by row, what the particles of the inclined mu(I) flow carry (docs/validation.md section 8,
"The pressure gradient on a sheared lattice"): for one CSV snapshot of a run of
configs/incline_mu_i.json (`--set 'output.formats=["csv"]'`), the granular particles binned in rows
one spacing high across the layer, and per row: the count, the spread of the heights (in spacings:
0 while the lattice keeps its rows), the mean velocity along the slope and its spread, 2 ||E'|| (the
shear rate the law sees) against du/dz between this row and the one below, the friction the law
gives, tau / p' = 2 eta ||E'|| / p' (against tan(theta) in a steady layer), and the EOS pressure over
p' (the weight the lattice's compression carries).

Reads OUT/resolved_scene.json (spacing, gravity, the first body's bed) and the snapshot.
Needs numpy: Debian's /usr/bin/python3 with python3-numpy.
Usage: scripts/incline_rows.py OUT [SNAPSHOT]  (default: the last of OUT/snapshots/)
"""
import csv
import json
import math
import os
import sys

import numpy as np


def main():
    out = sys.argv[1]
    snaps = sorted(f for f in os.listdir(os.path.join(out, "snapshots")) if f.endswith(".csv"))
    if not snaps and len(sys.argv) < 3:
        sys.exit(f"{out}/snapshots holds no CSV snapshot: run with --set 'output.formats=[\"csv\"]'")
    snap = sys.argv[2] if len(sys.argv) > 2 else os.path.join(out, "snapshots", snaps[-1])
    scene = json.load(open(os.path.join(out, "resolved_scene.json")))
    dl = scene["particle_spacing"]
    bed = scene["bodies"][0]["min"][1]
    phase = scene["phases"][0]["name"]
    gx, gy = scene["gravity"][0], scene["gravity"][1]
    theta = math.atan2(abs(gx), abs(gy))
    rows = [r for r in csv.DictReader(open(snap)) if r["phase"] == phase]
    if not rows:
        sys.exit(f"{snap}: no particle of phase {phase}")

    def col(name):
        return np.array([float(r[name]) for r in rows])

    z, u = col("y") - bed, col("vx")
    rate, eta, p_eff, p = col("strain_rate"), col("viscosity"), col("effective_pressure"), col("pressure")
    print(f"{snap}: {len(rows)} particles, dl = {dl}, tan(theta) = {math.tan(theta):.4f}")
    print("   z/dl    n  z spread  u [m/s]  u spread  2||E'||   du/dz   tau/p'   p/p'")
    previous = None
    for k in range(int(math.ceil(z.max() / dl)) + 1):
        m = (z >= k * dl) & (z < (k + 1) * dl)
        if not m.any():
            continue
        zc, uc = z[m].mean(), u[m].mean()
        slope = (uc - previous[1]) / (zc - previous[0]) if previous else float("nan")
        previous = (zc, uc)
        loaded = m & (p_eff > 0)
        friction = np.mean(2 * eta[loaded] * rate[loaded] / p_eff[loaded]) if loaded.any() else float("nan")
        pressure = p[loaded].mean() / p_eff[loaded].mean() if loaded.any() else float("nan")
        print(f"  {zc / dl:5.2f}  {m.sum():3d}  {z[m].std() / dl:8.3f}  {uc:7.4f}  {u[m].std():8.4f}"
              f"  {2 * rate[m].mean():7.2f}  {slope:7.2f}  {friction:7.4f}  {pressure:5.3f}")


if __name__ == "__main__":
    sys.exit(main())
