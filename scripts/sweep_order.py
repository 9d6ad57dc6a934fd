#!/usr/bin/python3
"""The order of a figure's convergence in one knob of a `wcmps sweep` (docs/tradeoffs.md).

Standard library only (any python3).

Usage: scripts/sweep_order.py OUT [--knob particle_spacing] [--figure rmse_u_over_u0] [--runs REGEX]

Reads OUT/sweep.csv: the finished runs (those whose name matches REGEX, when given) that set KNOB,
in the run's own value (a `vary` sweep) or in its overrides (the base run's `set`, a `grid` or a
`runs` list: the last assignment of KNOB), and fits FIGURE = C * KNOB^p by least squares in
log-log. Prints each run's (knob, figure), the slope between neighbours and p. A figure that does
not fall with the knob gives p <= 0: no convergence, which the output says.

Exit status: 0 printed; 1 bad input (missing sweep.csv, fewer than two usable runs, two runs at one
value of KNOB).
"""
import argparse
import math
import re
import sys

from sweep_csv import number, read_rows


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("out")
    parser.add_argument("--knob", default="particle_spacing")
    parser.add_argument("--figure", default="rmse_u_over_u0")
    parser.add_argument("--runs", default="", help="only the runs whose name matches this regular expression")
    args = parser.parse_args()
    rows = read_rows(args.out, "sweep_order.py")
    if rows is None:
        return 1
    points = []
    for r in rows:
        if r.get("status") != "done":
            continue
        if args.runs and not re.search(args.runs, r["name"]):
            continue
        value = math.nan
        if r["knob"] == args.knob:
            value = number(r["value"])
        elif r["knob"] in ("base", "grid", "list"):  # a vary sweep's other knobs are left out
            for assignment in r["overrides"].split():
                key, _, v = assignment.partition("=")
                if key == args.knob:
                    value = number(v)
        y = number(r.get(args.figure))
        if math.isfinite(value) and value > 0 and math.isfinite(y) and y > 0:
            points.append((value, y, r["name"]))
    points.sort()
    for (x0, _, a), (x1, _, b) in zip(points, points[1:]):
        if x0 == x1:
            print(f"sweep_order.py: runs {a} and {b} both have {args.knob} = {x0:g}; choose one with --runs REGEX",
                  file=sys.stderr)
            return 1
    if len(points) < 2:
        print(f"sweep_order.py: fewer than two finished runs give {args.knob} and {args.figure}", file=sys.stderr)
        return 1
    print(f"{args.knob:>20} {args.figure:>20}  run")
    for x, y, name in points:
        print(f"{x:20.6g} {y:20.6g}  {name}")
    for (x0, y0, _), (x1, y1, _) in zip(points, points[1:]):
        print(f"slope from {x0:g} to {x1:g}: {math.log(y1 / y0) / math.log(x1 / x0):+.2f}")
    lx = [math.log(x) for x, _, _ in points]
    ly = [math.log(y) for _, y, _ in points]
    mx, my = sum(lx) / len(lx), sum(ly) / len(ly)
    p = sum((a - mx) * (b - my) for a, b in zip(lx, ly)) / sum((a - mx) ** 2 for a in lx)
    verdict = "" if p > 0 else " (no convergence: the figure does not fall with the knob)"
    print(f"order p of {args.figure} ~ {args.knob}^p (least squares, {len(points)} runs): {p:+.2f}{verdict}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
