#!/usr/bin/python3
"""Validation report of a wcmps axisymmetric (3-D) collapse run: PNG plots and a markdown table.

Needs Debian 12's /usr/bin/python3 with python3-matplotlib (scripts/install_deps.sh installs it);
standard library and matplotlib only (Agg backend, no display). scripts/report.py hands a run
folder over to this script when it holds spread.csv and no front.csv.

Usage: scripts/report_spread.py OUT [-o REPORT_DIR]

Reads what output.spread writes (docs/geometry.md, "Measuring a 3-D deposit"): OUT/resolved_scene.json,
OUT/spread.csv, OUT/spread_deposit.csv, OUT/deposit_height.csv and OUT/profiles/radial_index.csv
with its radial_NNNNNN.csv files; writes to REPORT_DIR (default OUT/report/):
  runout.png          (R - r0)/r0 against T = t / sqrt(h0/g), with the axisymmetric laws at
                      a = h0/r0 and the spread of the front over the azimuths
  height.png          the height on the axis over r0 against T, with the final-height laws
  radial_profiles.png the surface averaged over azimuths, h/r0 against r/r0, at T = 0, 1, 2, 3, 4,
                      5 and the last output
  deposit_map.png     the deposit's height map (top view) with the circle of the mean radius
  report.md           the measured runout, height, stop time and volume against the laws of
                      docs/reference_data.md section 6, each with a verdict (inside / outside)

Exit status: 0 report written; 1 bad input (missing OUT or spread.csv, malformed CSV or JSON);
2 bad command line; 3 matplotlib is missing.
"""
import argparse
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
# The readers, the plot saving and the error of the 2-D report: one way to read a run folder.
from report import ReportError, load_matplotlib, read_csv, read_json, save  # noqa: E402

# docs/reference_data.md section 6. Runout (R_inf - r0)/r0 = coef a^exponent; "low" for a below
# the break, "high" above it. "beads": a law of glass beads, the material of the shipped scenes
# (Lube et al. used sand and salt): the band checked spans those.
LAWS = [
    {"label": "Lube et al. 2004 (1.24 a / 1.6 a^1/2, break 1.7)", "break": 1.7,
     "low": (1.24, 1.0), "high": (1.6, 0.5), "beads": False},
    {"label": "Lajeunesse et al. 2004, read from the plot (1.2 a / 1.8 a^1/2, break 3)", "break": 3.0,
     "low": (1.2, 1.0), "high": (1.8, 0.5), "beads": True},
    {"label": "Lajeunesse et al. 2004, as quoted (1.35 a / 2.0 a^1/2)", "break": 3.0,
     "low": (1.35, 1.0), "high": (2.0, 0.5), "beads": True},
]
# docs/reference_data.md section 6: the scatter of the glass-bead data about the laws, +-25 % near
# a = 0.5 and +-15 % above the break; the band checked is the glass-bead laws' span widened by it.
SCATTER_LOW, SCATTER_HIGH = 0.25, 0.15
# H_inf = h0 (summit undisturbed) below a = 0.74 (Lube; Lajeunesse), within 5 % (the D1 criterion of
# scripts/report.py); above the summit's fall H_inf / r0 = 0.70 to 0.74 (Lajeunesse).
TRUNCATED_A, TRUNCATED_TOLERANCE = 0.74, 0.05
HEIGHT_SATURATED = (0.70, 0.74)
# Lube et al. 2004: the flow stops at about 3 sqrt(h0/g); accepted from 2 to 4 (as for D1).
STOP_T_LUBE, STOP_T_ACCEPTANCE = 3.0, (2.0, 4.0)
PROFILE_TIMES_T = (0, 1, 2, 3, 4, 5)

SPREAD_COLUMNS = ["t", "T", "radius", "radius_std", "radius_min", "radius_max", "runout", "height_axis",
                  "height_max", "volume", "bulk_particles", "kinetic_energy"]
DEPOSIT_COLUMNS = ["t_end", "t_stop", "T_stop", "t_front_stop", "T_front_stop", "r0", "h0", "a", "R", "R_std",
                   "R_min", "R_max", "runout", "H_axis", "H_axis_over_r0", "H_max", "volume", "initial_volume",
                   "volume_ratio"]


def law_runout(law, a):
    coef, exponent = law["low"] if a < law["break"] else law["high"]
    return coef * a ** exponent


def runout_band(a):
    beads = [law for law in LAWS if law["beads"]]
    values = [law_runout(law, a) for law in beads]
    scatter = SCATTER_LOW if a < min(law["break"] for law in beads) else SCATTER_HIGH
    return min(values) * (1 - scatter), max(values) * (1 + scatter)


def height_band(a):
    """H_inf / r0 accepted: a within 5 % below a = 0.74; the saturated 0.70 to 0.74 above 3."""
    if a < TRUNCATED_A:
        return a * (1 - TRUNCATED_TOLERANCE), a * (1 + TRUNCATED_TOLERANCE)
    if a > 3.0:
        return HEIGHT_SATURATED
    return None  # between the regimes the laws disagree (docs/reference_data.md section 6)


def verdict(x, band):
    if band is None or x is None or math.isnan(x):
        return "no reference"
    return "inside" if band[0] <= x <= band[1] else "outside"


def fmt(x, digits=3):
    return "n/a" if x is None or (isinstance(x, float) and math.isnan(x)) else f"{x:.{digits}g}"


class Run:
    def __init__(self, out):
        if not os.path.isdir(out):
            raise ReportError(f"{out}: no such output folder")
        self.out = out
        spread = os.path.join(out, "spread.csv")
        if not os.path.isfile(spread):
            raise ReportError(f"{spread}: missing (the scene has no output.spread)")
        self.spread = read_csv(spread, SPREAD_COLUMNS)
        scene_path = os.path.join(out, "resolved_scene.json")
        self.scene = read_json(scene_path)
        if not isinstance(self.scene, dict):
            raise ReportError(f"{scene_path}: expected a JSON object")
        spec = (self.scene.get("output") or {}).get("spread")
        if not isinstance(spec, dict):
            raise ReportError(f"{scene_path}: output.spread: missing")
        try:
            self.r0, self.h0 = float(spec["r0"]), float(spec["h0"])
            g = self.scene.get("gravity") or [0, 0, -9.81]
            self.g = math.sqrt(sum(float(c) ** 2 for c in g))
        except (KeyError, TypeError, ValueError):
            raise ReportError(f"{scene_path}: output.spread: expected r0, h0 and a gravity vector") from None
        if not (self.r0 > 0 and self.h0 > 0 and self.g > 0):
            raise ReportError(f"{scene_path}: output.spread: r0 = {self.r0}, h0 = {self.h0}, g = {self.g}")
        self.a = self.h0 / self.r0
        self.description = self.scene.get("description", "")
        deposit = os.path.join(out, "spread_deposit.csv")
        self.deposit = read_csv(deposit, DEPOSIT_COLUMNS)[-1] if os.path.isfile(deposit) else None
        self.map = None
        map_path = os.path.join(out, "deposit_height.csv")
        if os.path.isfile(map_path):
            self.map = read_csv(map_path, ["x", "y", "h"])
        self.profiles = []
        index = os.path.join(out, "profiles", "radial_index.csv")
        if os.path.isfile(index):
            for row in read_csv(index, ["file", "t", "T"], text_columns=("file",)):
                path = os.path.join(out, "profiles", os.path.basename(row["file"]))
                self.profiles.append((row["T"], read_csv(path, ["r", "h_mean", "h_max"])))


def plot_runout(plt, run, path):
    fig, ax = plt.subplots(figsize=(6, 4))
    T = [r["T"] for r in run.spread]
    r0 = run.r0
    ax.plot(T, [r["runout"] for r in run.spread], "k-", label="wcmps: mean radius")
    ax.fill_between(T, [(r["radius"] - r["radius_std"] - r0) / r0 for r in run.spread],
                    [(r["radius"] + r["radius_std"] - r0) / r0 for r in run.spread], color="0.8",
                    label="+- its spread over the azimuths")
    for law, style in zip(LAWS, ["--", ":", "-."]):
        ax.axhline(law_runout(law, run.a), linestyle=style, color="C0", label=law["label"])
    lo, hi = runout_band(run.a)
    ax.axhspan(lo, hi, color="C0", alpha=0.1, label="band checked (laws and the data's scatter)")
    ax.set_xlabel("T = t / sqrt(h0/g)")
    ax.set_ylabel("(R - r0) / r0")
    ax.set_title(f"Runout, a = {run.a:.3g}")
    ax.legend(fontsize=6)
    fig.tight_layout()
    save(fig, path)
    plt.close(fig)


def plot_height(plt, run, path):
    fig, ax = plt.subplots(figsize=(6, 4))
    T = [r["T"] for r in run.spread]
    ax.plot(T, [r["height_axis"] / run.r0 for r in run.spread], "k-", label="wcmps: on the axis")
    ax.plot(T, [r["height_max"] / run.r0 for r in run.spread], "k:", label="wcmps: highest column")
    band = height_band(run.a)
    if band:
        ax.axhspan(band[0], band[1], color="C1", alpha=0.2, label="final height, docs/reference_data.md 6")
    ax.set_xlabel("T = t / sqrt(h0/g)")
    ax.set_ylabel("H / r0")
    ax.legend(fontsize=7)
    fig.tight_layout()
    save(fig, path)
    plt.close(fig)


def plot_profiles(plt, run, path):
    fig, ax = plt.subplots(figsize=(6, 4))
    chosen = []
    for target in PROFILE_TIMES_T:
        if run.profiles:
            best = min(run.profiles, key=lambda p: abs(p[0] - target))
            if abs(best[0] - target) <= 0.5 and best not in chosen:
                chosen.append(best)
    if run.profiles and run.profiles[-1] not in chosen:
        chosen.append(run.profiles[-1])
    for T, rows in chosen:
        ax.plot([r["r"] / run.r0 for r in rows], [r["h_mean"] / run.r0 for r in rows], label=f"T = {T:.2f}")
    ax.set_xlabel("r / r0")
    ax.set_ylabel("h / r0 (mean over azimuths)")
    ax.legend(fontsize=7)
    fig.tight_layout()
    save(fig, path)
    plt.close(fig)


def plot_map(plt, run, path):
    fig, ax = plt.subplots(figsize=(5, 4.5))
    xs = sorted({p["x"] for p in run.map})
    ys = sorted({p["y"] for p in run.map})
    ix = {x: k for k, x in enumerate(xs)}
    iy = {y: k for k, y in enumerate(ys)}
    grid = [[0.0] * len(xs) for _ in ys]
    for p in run.map:
        grid[iy[p["y"]]][ix[p["x"]]] = p["h"] * 1000
    mesh = ax.pcolormesh(xs, ys, grid, shading="nearest", cmap="viridis")
    fig.colorbar(mesh, ax=ax, label="h [mm]")
    if run.deposit:
        c = (run.scene.get("output") or {}).get("spread", {}).get("centre", [0, 0])
        circle = plt.Circle((c[0], c[1]), run.deposit["R"], fill=False, color="w", linestyle="--")
        ax.add_patch(circle)
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title("Deposit (dashed: the mean front radius)")
    fig.tight_layout()
    save(fig, path)
    plt.close(fig)


def rows_of(run):
    final = run.deposit or {
        "runout": run.spread[-1]["runout"], "H_axis_over_r0": run.spread[-1]["height_axis"] / run.r0,
        "T_front_stop": math.nan, "T_stop": math.nan, "volume_ratio": math.nan, "R_std": run.spread[-1]["radius_std"]}
    band = runout_band(run.a)
    rows = [("runout (R - r0)/r0, band of the laws and the data's scatter", fmt(final["runout"]),
             f"{fmt(band[0])} to {fmt(band[1])}", verdict(final["runout"], band))]
    for law in LAWS:
        rows.append((f"runout against {law['label']}", fmt(final["runout"]), fmt(law_runout(law, run.a)),
                     f"{100 * (final['runout'] / law_runout(law, run.a) - 1):+.0f} %"))
    hb = height_band(run.a)
    rows.append(("height on the axis H/r0", fmt(final["H_axis_over_r0"]),
                 "n/a (the laws disagree here)" if hb is None else f"{fmt(hb[0])} to {fmt(hb[1])}",
                 verdict(final["H_axis_over_r0"], hb)))
    rows.append(("front stop T (Lube: about 3)", fmt(final["T_front_stop"]),
                 f"{STOP_T_ACCEPTANCE[0]:g} to {STOP_T_ACCEPTANCE[1]:g}",
                 verdict(final["T_front_stop"], STOP_T_ACCEPTANCE)))
    rows.append(("kinetic-energy stop T", fmt(final["T_stop"]), "(for the record)", ""))
    rows.append(("front radius's spread over the azimuths / r0", fmt(final["R_std"] / run.r0), "(roundness)", ""))
    rows.append(("deposit volume / column's (height map)", fmt(final["volume_ratio"]), "(for the record)", ""))
    return rows


def write_report(run, report_dir, figures):
    lines = ["# Axisymmetric collapse report", "",
             f"Run: `{run.out}`; a = h0/r0 = {run.a:.3g} (r0 = {run.r0:.4g} m, h0 = {run.h0:.4g} m, "
             f"sqrt(h0/g) = {math.sqrt(run.h0 / run.g):.3g} s). References: docs/reference_data.md section 6.", ""]
    if run.description:
        lines += [f"> {run.description}", ""]
    if run.deposit is None:
        lines += ["**No spread_deposit.csv**: the run stopped early; the values are the last output's.", ""]
    lines += ["| measure | wcmps | reference | verdict |", "|---|---|---|---|"]
    lines += [f"| {a} | {b} | {c} | {d} |" for a, b, c, d in rows_of(run)]
    lines.append("")
    for title, file in figures:
        lines += [f"## {title}", f"![{title}]({file})", ""]
    path = os.path.join(report_dir, "report.md")
    with open(path, "w") as f:
        f.write("\n".join(lines))
    return path


def main(argv=None):
    parser = argparse.ArgumentParser(prog="report_spread.py",
                                     description="Report (PNG plots and report.md) of a wcmps axisymmetric run.",
                                     epilog="Needs /usr/bin/python3 with python3-matplotlib (Debian 12).")
    parser.add_argument("out", metavar="OUT", help="the run's output folder")
    parser.add_argument("-o", "--output", metavar="REPORT_DIR", help="where to write (default: OUT/report)")
    args = parser.parse_args(argv)
    plt = load_matplotlib()
    try:
        run = Run(args.out)
        report_dir = args.output or os.path.join(args.out, "report")
        try:
            os.makedirs(report_dir, exist_ok=True)
        except OSError as e:
            raise ReportError(f"{report_dir}: cannot create the report folder: {e.strerror}") from None
        figures = [("Runout", "runout.png"), ("Height on the axis", "height.png"),
                   ("Surface averaged over azimuths", "radial_profiles.png")]
        plot_runout(plt, run, os.path.join(report_dir, "runout.png"))
        plot_height(plt, run, os.path.join(report_dir, "height.png"))
        plot_profiles(plt, run, os.path.join(report_dir, "radial_profiles.png"))
        if run.map:
            figures.append(("Deposit height map", "deposit_map.png"))
            plot_map(plt, run, os.path.join(report_dir, "deposit_map.png"))
        path = write_report(run, report_dir, figures)
    except ReportError as e:
        sys.stderr.write(f"report_spread.py: {e}\n")
        return 1
    print(f"report_spread.py: wrote {path} and {len(figures)} plots in {report_dir}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
