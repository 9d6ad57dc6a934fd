#!/usr/bin/python3
"""The spread of repeated runs in a `wcmps sweep` (docs/tradeoffs.md section 1).

Standard library only (any python3).

Usage: scripts/sweep_spread.py OUT [--figures runout,H,surface_rmse_vs_finest] [--group REGEX]

Reads OUT/sweep.csv and groups its finished runs: by default a run's group is its name without the
leading "NNN_" and the last "_suffix" (000_2d_g_fast_a and 005_2d_g_fast_b are one group,
2d_g_fast); with --group, the first capturing group of REGEX matched against the name (runs that do
not match are left out). Prints a Markdown table, one row per group: the number of runs, the mean
wall time and, per figure, the mean and the range (min to max). H and surface_rmse_vs_finest are
printed in mm, the *_vs_finest and *_vs_reference ratios (other than the surface RMSE) in %.

Exit status: 0 printed; 1 bad input (no sweep.csv, an unknown figure, no finished run).
"""
import argparse
import math
import re
import sys

from sweep_csv import number, read_rows


def default_group(name):
    stem = re.sub(r"^\d+_", "", name)
    return stem.rsplit("_", 1)[0] if "_" in stem else stem


def scaled(figure, value):
    """The value as printed, and its unit."""
    if figure in ("H", "L", "surface_rmse_vs_finest"):
        return value * 1000.0, "mm"
    if figure.endswith("_vs_finest") or figure.endswith("_vs_reference"):
        return value * 100.0, "%"
    return value, ""


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("out")
    parser.add_argument("--figures", default="runout,H,surface_rmse_vs_finest")
    parser.add_argument("--group", default="", help="a regular expression whose first group names a run's group")
    args = parser.parse_args()
    rows = read_rows(args.out, "sweep_spread.py")
    if rows is None:
        return 1
    figures = [x for x in args.figures.split(",") if x]
    for figure in figures:
        if rows and figure not in rows[0]:
            print(f"sweep_spread.py: {figure} is not a column of {args.out}/sweep.csv", file=sys.stderr)
            return 1
    groups = {}
    for r in rows:
        if r.get("status") != "done":
            continue
        if args.group:
            m = re.search(args.group, r["name"])
            if not m:
                continue
            key = m.group(1) if m.groups() else m.group(0)
        else:
            key = default_group(r["name"])
        groups.setdefault(key, []).append(r)
    if not groups:
        print(f"sweep_spread.py: no finished run in {args.out}/sweep.csv", file=sys.stderr)
        return 1
    head = ["group", "runs", "wall [s], mean"]
    for figure in figures:
        unit = scaled(figure, 1.0)[1]
        head.append(f"{figure}{' [' + unit + ']' if unit else ''}: mean (min to max)")
    print("| " + " | ".join(head) + " |")
    print("|---|" + "---:|" * (len(head) - 1))
    for key, members in groups.items():
        walls = [number(r["wall_seconds"]) for r in members]
        cells = [key, str(len(members)), f"{sum(walls) / len(walls):.1f}"]
        for figure in figures:
            values = [scaled(figure, number(r[figure]))[0] for r in members]
            values = [v for v in values if math.isfinite(v)]
            if not values:
                cells.append("-")
                continue
            mean = sum(values) / len(values)
            cells.append(f"{mean:.3g} ({min(values):.3g} to {max(values):.3g})")
        print("| " + " | ".join(cells) + " |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
