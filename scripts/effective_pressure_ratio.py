#!/usr/bin/env python3
"""Effective pressure of a granular column against the static rho_b g h, in height bands.

Usage: scripts/effective_pressure_ratio.py SNAPSHOT.csv --phase NAME --bulk-density RHO_B
       [--g 9.81] [--spacing DL] [--x-range X0 X1] [--bands N]
Reads a wcmps CSV snapshot with the fields effective_pressure, pressure and yielded; h is measured
from the phase's highest particle plus half a spacing. Prints, per band, the mean p'/(rho_b g h),
the mean p/(rho_b g h), its standard deviation, the share of yielded particles and the share with
p' = 0. Any python3.
"""
import argparse
import csv
import statistics

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("snapshot")
parser.add_argument("--phase", required=True)
parser.add_argument("--bulk-density", type=float, required=True, help="rho_b [kg/m^3]")
parser.add_argument("--g", type=float, default=9.81)
parser.add_argument("--spacing", type=float, required=True, help="particle spacing dl [m]")
parser.add_argument("--x-range", type=float, nargs=2, default=None, help="only particles with X0 < x < X1")
parser.add_argument("--bands", type=int, default=4)
args = parser.parse_args()

with open(args.snapshot) as fh:
    rows = [r for r in csv.DictReader(fh) if r["phase"] == args.phase]
if not rows:
    raise SystemExit(f"{args.snapshot}: no particle of phase '{args.phase}'")
for key in ("effective_pressure", "pressure", "yielded"):
    if key not in rows[0]:
        raise SystemExit(f"{args.snapshot}: no column '{key}' (output.fields must include it)")
if args.x_range:
    rows = [r for r in rows if args.x_range[0] < float(r["x"]) < args.x_range[1]]
top = max(float(r["y"]) for r in rows) + 0.5 * args.spacing
bottom = min(float(r["y"]) for r in rows)
width = (top - bottom) / args.bands
print("band [m]            p'/static  p/static  sd(p/static)  yielded  p'=0")
for k in range(args.bands):
    lo, hi = bottom + k * width, bottom + (k + 1) * width
    band = [r for r in rows if lo <= float(r["y"]) < hi]
    if not band:
        continue
    static = [args.bulk_density * args.g * (top - float(r["y"])) for r in band]
    ep = [float(r["effective_pressure"]) / s for r, s in zip(band, static)]
    p = [float(r["pressure"]) / s for r, s in zip(band, static)]
    y = [float(r["yielded"]) for r in band]
    zero = [1.0 if float(r["effective_pressure"]) <= 0 else 0.0 for r in band]
    print(f"{lo:.4f} to {hi:.4f}   {statistics.mean(ep):9.3f} {statistics.mean(p):9.3f} {statistics.pstdev(p):13.3f} "
          f"{statistics.mean(y):8.2f} {statistics.mean(zero):5.2f}")
