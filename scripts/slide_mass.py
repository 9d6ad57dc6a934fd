#!/usr/bin/env python3
"""The travel of a slide's mass (docs/validation.md, "3-D landslide"): from the first and last CSV
snapshots of a run (`--set 'output.formats=["csv"]'`), the phase's centre of mass at both, its drop
and horizontal travel, tan(alpha) = drop / travel (the energy line, docs/reference_data.md
section 7), the share of its particles left at x below X_SLOPE, and its foremost particle's x.

Usage: scripts/slide_mass.py OUT [PHASE] [X_SLOPE]  (default beads, 0.15 m: the slope's foot of
configs/landslide_3d.json). Any python3.
"""
import csv
import glob
import math
import sys

if len(sys.argv) < 2:
    sys.exit(__doc__)
run = sys.argv[1]
phase = sys.argv[2] if len(sys.argv) > 2 else "beads"
x_slope = float(sys.argv[3]) if len(sys.argv) > 3 else 0.15
snaps = sorted(glob.glob(run + "/snapshots/snapshot_[0-9]*.csv"))
if len(snaps) < 2:
    sys.exit(f"{run}/snapshots: expected at least two snapshot_NNNNNN.csv (run with output.formats csv)")


def mass(path):
    with open(path) as fh:
        x = [(float(r["x"]), float(r["y"]), float(r["z"])) for r in csv.DictReader(fh) if r["phase"] == phase]
    if not x:
        sys.exit(f"{path}: no particle of phase {phase}")
    centre = [sum(p[k] for p in x) / len(x) for k in range(3)]
    return centre, sum(p[0] < x_slope for p in x) / len(x), max(p[0] for p in x), len(x)


c0, _, _, n0 = mass(snaps[0])
c1, share, front, n1 = mass(snaps[-1])
drop = c0[2] - c1[2]
travel = math.hypot(c1[0] - c0[0], c1[1] - c0[1])
print(f"particles {n0} -> {n1}; centre of mass {c0} -> {c1}")
print(f"drop {drop:.4f} m over {travel:.4f} m: tan(alpha) {drop / travel:.3f}; "
      f"share left at x < {x_slope} m {share:.3f}; foremost x {front:.3f} m")
