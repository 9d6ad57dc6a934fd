#!/usr/bin/python3
"""A markdown table of a `wcmps sweep`'s runs: cost and accuracy side by side (docs/tradeoffs.md).

Standard library only (any python3).

Usage: scripts/sweep_table.py OUT [--against finest|reference|both] [--base RUN]

Reads OUT/sweep.csv and prints one row per run: the knob and its value, particles, steps, wall
seconds, the cost per particle-step and per particle and simulated second (wall time over phase
+ wall particles), the peak memory, then the deposit's figures (runout, H in mm) with their
differences against the finest run (`_vs_finest`, in percent) and the reference (`_vs_reference`),
the surface RMSE against the finest run in mm, the velocity profile's RMSE where the scene records
one, and the status (a failed run with its reason). With --base RUN the comparison columns are
against that run instead of the finest: the runout and H from sweep.csv, the surface RMSE from the
runs' last profiles (OUT/runs/NAME/profiles), computed as wcmps sweep computes it (docs/sweep.md).

Exit status: 0 printed; 1 bad input (missing or malformed sweep.csv).
"""
import argparse
import csv
import math
import os
import sys

from sweep_csv import number, read_rows


def last_profile(out, name):
    """The last surface profile of a run: [(x, h_smooth)], [] where there is none."""
    folder = os.path.join(out, "runs", name, "profiles")
    try:
        with open(os.path.join(folder, "index.csv"), newline="") as f:
            index = list(csv.DictReader(f))
        with open(os.path.join(folder, index[-1]["file"]), newline="") as f:
            return [(number(r["x"]), number(r["h_smooth"])) for r in csv.DictReader(f)]
    except (OSError, IndexError, KeyError, csv.Error):
        return []


def height_at(profile, x):
    """Linear between the points, the first height behind the first point, 0 past the last."""
    if x <= profile[0][0]:
        return profile[0][1]
    if x > profile[-1][0]:
        return 0.0
    for (x0, h0), (x1, h1) in zip(profile, profile[1:]):
        if x <= x1:
            return h0 + (h1 - h0) * (x - x0) / (x1 - x0) if x1 > x0 else h1
    return profile[-1][1]


def surface_rmse(profile, reference):
    if not profile or not reference:
        return math.nan
    points = [x for x, _ in reference] + [x for x, _ in profile]
    return math.sqrt(sum((height_at(profile, x) - height_at(reference, x)) ** 2 for x in points) / len(points))


def fmt(v, spec):
    return "-" if not math.isfinite(v) else format(v, spec)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("out")
    parser.add_argument("--against", choices=["finest", "reference", "both"], default="both")
    parser.add_argument("--base", help="compare with this run instead of the finest")
    args = parser.parse_args()
    path = os.path.join(args.out, "sweep.csv")
    rows = read_rows(args.out, "sweep_table.py")
    if rows is None:
        return 1
    if not rows or "name" not in rows[0]:
        print(f"sweep_table.py: {path}: no runs", file=sys.stderr)
        return 1
    cols = rows[0].keys()
    by_name = {r["name"]: r for r in rows}
    if args.base:
        if args.base not in by_name:
            print(f"sweep_table.py: no run {args.base} in {path}", file=sys.stderr)
            return 1
        base, base_profile = by_name[args.base], last_profile(args.out, args.base)
        for r in rows:
            for figure in ("runout", "H"):
                v, b = number(r[figure]), number(base[figure])
                r[figure + "_vs_finest"] = str((v - b) / abs(b)) if math.isfinite(v) and b else "nan"
            r["surface_rmse_vs_finest"] = str(surface_rmse(last_profile(args.out, r["name"]), base_profile)
                                              if r["status"] == "done" else math.nan)
        cols = list(cols) + ["surface_rmse_vs_finest"]
    against = args.base or "finest"
    deposit = any(math.isfinite(number(r.get("runout"))) for r in rows)
    profile = any(math.isfinite(number(r.get("rmse_u_over_u0"))) for r in rows)
    head = ["run", "value", "particles", "steps", "wall [s]", "µs / particle-step",
            "s / (particle s simulated)", "peak [MB]"]
    if deposit:
        head += ["runout", "H [mm]"]
        if args.against in ("finest", "both"):
            head += [f"runout vs {against}", f"H vs {against}"]
            if "surface_rmse_vs_finest" in cols:
                head += [f"surface RMSE vs {against} [mm]"]
        if args.against in ("reference", "both") and "runout_vs_reference" in cols:
            head += ["runout vs reference"]
    if profile:
        head += ["RMSE u/u0"]
    head += ["status"]
    print("| " + " | ".join(head) + " |")
    print("|" + "|".join(["---"] * 2 + ["---:"] * (len(head) - 3) + ["---"]) + "|")
    for r in rows:
        n = number(r["phase_particles"]) + number(r["wall_particles"])
        steps, wall, t = number(r["steps"]), number(r["wall_seconds"]), number(r["t_reached"])
        value = "(base)" if r["knob"] == "base" else "(in the name)" if r["knob"] == "list" else r["value"]
        cells = [r["name"], value, fmt(number(r["phase_particles"]), ".0f"), fmt(steps, ".0f"),
                 fmt(wall, ".1f"), fmt(1e6 * wall / (n * steps) if n and steps else math.nan, ".2f"),
                 fmt(wall / (n * t) if n and t else math.nan, ".3g"), fmt(number(r["peak_rss_mb"]), ".0f")]
        if deposit:
            cells += [fmt(number(r["runout"]), ".3f"), fmt(1e3 * number(r["H"]), ".1f")]
            if args.against in ("finest", "both"):
                cells += [fmt(100 * number(r.get("runout_vs_finest")), "+.1f") + ("" if not math.isfinite(number(r.get("runout_vs_finest"))) else " %"),
                          fmt(100 * number(r.get("H_vs_finest")), "+.1f") + ("" if not math.isfinite(number(r.get("H_vs_finest"))) else " %")]
                if "surface_rmse_vs_finest" in cols:
                    cells += [fmt(1e3 * number(r["surface_rmse_vs_finest"]), ".2f")]
            if args.against in ("reference", "both") and "runout_vs_reference" in cols:
                v = number(r["runout_vs_reference"])
                cells += [fmt(100 * v, "+.0f") + (" %" if math.isfinite(v) else "")]
        if profile:
            cells += [fmt(number(r["rmse_u_over_u0"]), ".4f")]
        status = r["status"] if r["status"] == "done" else f"{r['status']}: {r['reason'][:90]}"
        cells += [status]
        print("| " + " | ".join(cells) + " |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
