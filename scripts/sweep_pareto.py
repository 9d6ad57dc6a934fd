#!/usr/bin/python3
"""The Pareto plot of a `wcmps sweep`: error against wall time, one curve per knob.

Needs Debian 12's /usr/bin/python3 with the package python3-matplotlib
(`apt-get install -y python3-matplotlib`; scripts/install_deps.sh installs it). It uses only the
standard library and matplotlib (Agg backend, no display). `wcmps sweep` runs it when the sweep
ends; run it by hand to redraw.

Usage: scripts/sweep_pareto.py OUT [-o FILE]

Reads OUT/sweep.csv (its `error` column: the figure the sweep names in OUT/summary.md, as an
absolute value; `pareto`: 1 for the runs on the front, as wcmps computed it) and OUT/sweep_plan.json,
and writes FILE (default OUT/pareto.png): each finished run at (wall seconds, error), the runs of
one knob and the base run joined in the order of their cost (the runs of a grid or a list, up to 24,
named beside their points), the base run circled, the front drawn
as a step line through its runs; an error of 0 (the finest run against itself) is drawn at a third
of the smallest non-zero one, as the axis label says.

Exit status: 0 written; 1 bad input (missing or malformed files, no finished run with an error);
2 bad command line; 3 matplotlib is missing.
"""
import argparse
import csv
import json
import math
import os
import sys


def number(text):
    try:
        return float(text)
    except (TypeError, ValueError):
        return math.nan


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("out", help="the sweep's output folder")
    parser.add_argument("-o", dest="file", help="the PNG to write (default OUT/pareto.png)")
    args = parser.parse_args()
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("sweep_pareto.py: matplotlib is missing: apt-get install -y python3-matplotlib "
              "(for /usr/bin/python3)", file=sys.stderr)
        return 3
    table = os.path.join(args.out, "sweep.csv")
    plan_file = os.path.join(args.out, "sweep_plan.json")
    try:
        with open(table, newline="") as f:
            rows = list(csv.DictReader(f))
        with open(plan_file) as f:
            plan = json.load(f)
    except (OSError, json.JSONDecodeError, csv.Error) as e:
        print(f"sweep_pareto.py: {e}", file=sys.stderr)
        return 1
    if rows and "error" not in rows[0]:
        print(f"sweep_pareto.py: {table} has no error column", file=sys.stderr)
        return 1
    done = [r for r in rows if r["status"] == "done" and math.isfinite(number(r["error"]))]
    if not done:
        print(f"sweep_pareto.py: {table}: no finished run with an error figure", file=sys.stderr)
        return 1
    error_name = plan.get("error") or ""
    with open(os.path.join(args.out, "summary.md")) as f:
        for line in f:
            if line.startswith("- error: |"):
                error_name = line.split("|")[1]
    base = [r for r in done if r["knob"] == "base"]
    knobs = []
    for r in done:
        if r["knob"] not in ("base",) and r["knob"] not in knobs:
            knobs.append(r["knob"])
    fig, ax = plt.subplots(figsize=(7.5, 5))
    floor = min([number(r["error"]) for r in done if number(r["error"]) > 0] or [1e-6]) / 3
    def y(r):
        e = number(r["error"])
        return e if e > 0 else floor
    for knob in knobs:
        members = [r for r in done if r["knob"] == knob] + base
        members.sort(key=lambda r: number(r["wall_seconds"]))
        xs = [number(r["wall_seconds"]) for r in members]
        ys = [y(r) for r in members]
        label = knob.split(".")[-1] if knob not in ("grid", "list") else knob
        ax.plot(xs, ys, "o-" if knob not in ("grid", "list") else "o", label=label, alpha=0.8)
        if knob in ("grid", "list") and len(members) <= 24:  # no knob to read the points by: their names
            for r, x, yy in zip(members, xs, ys):
                ax.annotate(r["name"].split("_", 1)[-1], (x, yy), textcoords="offset points", xytext=(4, 3),
                            fontsize=6.5, alpha=0.85)
    if base and not knobs:
        ax.plot([number(base[0]["wall_seconds"])], [y(base[0])], "o", label="base")
    if base:
        ax.plot([number(base[0]["wall_seconds"])], [y(base[0])], "ks", mfc="none", ms=10, label="base run")
    front = sorted([r for r in done if r.get("pareto") == "1"], key=lambda r: number(r["wall_seconds"]))
    if front:
        fx, fy = [], []
        for r in front:
            fx.append(number(r["wall_seconds"]))
            fy.append(y(r))
        ax.step(fx, fy, where="post", color="k", lw=1.2, ls="--", label="Pareto front")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("wall time per run [s]")
    ax.set_ylabel(f"|{error_name}|" + (f" (0 drawn at {floor:.2g})" if any(number(r['error']) == 0 for r in done) else ""))
    ax.set_title(os.path.basename(plan.get("sweep_file", "sweep")))
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    target = args.file or os.path.join(args.out, "pareto.png")
    fig.savefig(target + ".tmp.png", dpi=120)
    os.replace(target + ".tmp.png", target)
    print(target)
    return 0


if __name__ == "__main__":
    sys.exit(main())
