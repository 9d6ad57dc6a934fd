#!/usr/bin/env python3
"""Difference of two velocity profiles (wcmps OUT/profile.csv) in units of a reference velocity.

Usage: scripts/profile_diff.py A/profile.csv B/profile.csv --u0 U0
Prints the RMS and the largest |u_A - u_B| / u0 over the bins both hold. Any python3 works.
"""
import argparse
import csv
import math

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("a")
parser.add_argument("b")
parser.add_argument("--u0", type=float, required=True, help="reference velocity (e.g. u0 of profile_summary.json)")
args = parser.parse_args()


def read(path):
    with open(path) as fh:
        rows = list(csv.reader(fh))
    if len(rows) < 2 or rows[0][1] != "u":
        raise SystemExit(f"{path}: expected a wcmps profile.csv (columns position,u,...)")
    return {round(float(r[0]), 9): float(r[1]) for r in rows[1:]}


a, b = read(args.a), read(args.b)
common = sorted(set(a) & set(b))
if not common:
    raise SystemExit(f"{args.a} and {args.b}: no bin in common")
d = [(a[y] - b[y]) / args.u0 for y in common]
print(f"bins {len(common)}  rms {math.sqrt(sum(x * x for x in d) / len(d)):.3g}  max {max(abs(x) for x in d):.3g}")
