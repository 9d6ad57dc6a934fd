#!/usr/bin/env python3
"""How far a channel run's velocity profile is from symmetric about the centre line.

Reads OUT/profile_history.csv and OUT/profile_summary.json (output.profile with a reference) and
OUT/diagnostics.csv; prints the largest |u(y) - u(-y)| / u0 over every output and when, and the
largest |n/n0 - 1| (diagnostics' max_density_error) after the start (docs/validation.md section 8).
Any python3; usage: profile_symmetry.py OUT
"""
import csv
import json
import os
import sys


def main():
    out = sys.argv[1]
    u0 = json.load(open(os.path.join(out, "profile_summary.json")))["u0"]
    across = None
    profiles = {}
    for r in csv.DictReader(open(os.path.join(out, "profile_history.csv"))):
        across = across or [k for k in r if k not in ("t", "u", "count", "u_analytic", "yielded_fraction")][0]
        profiles.setdefault(float(r["t"]), []).append((float(r[across]), float(r["u"])))
    worst, when = 0.0, 0.0
    for t, bins in profiles.items():
        u = [v for _, v in sorted(bins)]
        a = max(abs(u[k] - u[-1 - k]) for k in range(len(u))) / u0
        if a > worst:
            worst, when = a, t
    diag = list(csv.DictReader(open(os.path.join(out, "diagnostics.csv"))))
    density = max(float(r["max_density_error"]) for r in diag[1:])
    print(f"largest asymmetry {worst:.4f} u0 at t = {when:.4g}; largest |n/n0 - 1| after the start {density:.4f}")


if __name__ == "__main__":
    main()
