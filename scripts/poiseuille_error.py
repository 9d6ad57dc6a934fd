#!/usr/bin/env python3
"""RMS error of u/u0 against the Newtonian plane Poiseuille profile u = f (h^2 - y^2) / (2 eta).

Usage: scripts/poiseuille_error.py SNAPSHOT.csv --force F --viscosity ETA --half-width H [--phase NAME]
Reads a wcmps CSV snapshot (output.formats: ["csv"]); prints the RMSE of u/u0 over the phase's
particles, u0 = f h^2 / (2 eta). Any python3 works (no third-party modules).
"""
import argparse
import csv
import math

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("snapshot")
parser.add_argument("--force", type=float, required=True, help="body force per unit volume f [N/m^3]")
parser.add_argument("--viscosity", type=float, required=True, help="dynamic viscosity eta [Pa s]")
parser.add_argument("--half-width", type=float, required=True, help="h: walls at y = +-h [m]")
parser.add_argument("--phase", default="fluid")
args = parser.parse_args()
h, f, eta = args.half_width, args.force, args.viscosity
u0 = f * h * h / (2 * eta)
sq, n = 0.0, 0
with open(args.snapshot) as fh:
    for row in csv.DictReader(fh):
        if row["phase"] != args.phase:
            continue
        y, u = float(row["y"]), float(row["vx"])
        sq += ((u - f * (h * h - y * y) / (2 * eta)) / u0) ** 2
        n += 1
if n == 0:
    raise SystemExit(f"{args.snapshot}: no particle of phase '{args.phase}'")
print(f"{math.sqrt(sq / n):.6g}")
