#!/usr/bin/env python3
"""The viscoplastic Poiseuille family of docs/validation.md section 8: plane Poiseuille flows of the
Herschel-Bulkley law tau = tau_y + K gdot^beta (K = eta_0 2^(1 - beta), docs/validation.md section 8)
over a grid of yield stress, consistency and index, each run from configs/poiseuille_bingham.json to
T_END with and/or without the particle_shifting hook.

The body force of each case is the one that makes the analytic centre-line velocity u0 = 2 (so one
sound speed, c0 = 10 u0, keeps every case at Mach 0.1 and the time step is the same); the walls stay
at y = +-0.5. Prints a markdown table: the force and plug half-width y0 = tau_y / f, the RMSE of
u/u0 at the end and its largest value over the last half of the run (the summary's
max_rmse_last_half), the largest |u(y) - u(-y)| / u0, the largest density error |n*/n0 - 1| after
t = 0.5, the exit status and the wall time. Each run's folder keeps profile_history.csv,
profile_error.csv and diagnostics.csv.

Any python3. Usage:
  scripts/poiseuille_family.py [-b BUILD] [-o OUT] [-s SPACING] [-t THREADS] [-T T_END]
                               [--shifting on|off|both] [--start parabolic|steady] [--cases 1,3,...]
                               [--set KEY=VALUE ...]
Example, the corrected strain-rate operator (docs/validation.md section 8):
  scripts/poiseuille_family.py -s 0.05 --set numerics.strain_rate=corrected
"""
import argparse
import csv
import json
import math
import os
import shutil
import subprocess
import sys
import time

HALF_WIDTH = 0.5
U0 = 2.0
# (tau_y, eta_0, beta): the corners of tau_y in {0, 0.5, 1}, eta_0 in {0.05, 0.25}, beta in {0.3, 1.5},
# and the Bingham and beta = 0.5 cases between them.
CASES = [
    (0.0, 0.05, 0.3), (0.0, 0.05, 1.5), (0.0, 0.25, 0.3), (0.0, 0.25, 1.5),
    (0.5, 0.05, 0.3), (0.5, 0.05, 1.5), (0.5, 0.25, 0.3), (0.5, 0.25, 1.5),
    (1.0, 0.05, 0.3), (1.0, 0.05, 1.5), (1.0, 0.25, 0.3), (1.0, 0.25, 1.5),
    (0.5, 0.25, 1.0), (1.0, 0.25, 0.5),
]


def centre_velocity(force, tau_y, eta_0, beta):
    """u0 of the closed form (docs/validation.md section 8): beta/((beta+1) f) K^(-1/beta) (f h - tau_y)^(1+1/beta)."""
    k = eta_0 * 2 ** (1 - beta)
    sheared = max(force * HALF_WIDTH - tau_y, 0.0)
    return beta / ((beta + 1) * force) * k ** (-1 / beta) * sheared ** (1 + 1 / beta)


def force_for(tau_y, eta_0, beta):
    """The body force giving u0 = U0 (u0 grows monotonically with f; bisection in log f)."""
    lo, hi = max(tau_y / HALF_WIDTH, 1e-9) * (1 + 1e-9), 1e6
    for _ in range(200):
        mid = math.sqrt(lo * hi)
        lo, hi = (lo, mid) if centre_velocity(mid, tau_y, eta_0, beta) > U0 else (mid, hi)
    return math.sqrt(lo * hi)


def rheology(tau_y, eta_0, beta):
    law = {"model": "herschel_bulkley", "eta_0": eta_0, "beta": beta, "cohesion": tau_y,
           "regularisation": "exponential", "m": 200.0}
    if beta < 1 or tau_y > 0:
        law["eta_max"] = 1000.0  # the plug's viscosity (the law is unbounded at rest)
    if beta > 1 and tau_y == 0:
        law["eta_min"] = 1e-3  # the law vanishes on the centre line
    return law


def run_case(args, index, shifting):
    tau_y, eta_0, beta = CASES[index]
    force = force_for(tau_y, eta_0, beta)
    spacing = args.spacing
    length = max(0.25, 7 * spacing)  # at least 3 r_e (r_e = 2.1 d_p) along the periodic axis
    name = f"case{index + 1:02d}_{'shift' if shifting else 'plain'}"
    out = os.path.join(args.out, name)
    sets = [
        f"particle_spacing={spacing}", f"domain.max=[{length},0.6]", f"bodies[0].max=[{length},0.5]",
        f"boundaries[1].max=[{length},-0.5]", f"boundaries[2].max=[{length},0.6]",
        f"gravity=[{force},0.0]", f"time.t_end={args.t_end}", f"numerics.eos.sound_speed={10 * U0}",
        f"bodies[0].velocity=[{U0},0.0]", "phases[0].rheology=" + json.dumps(rheology(tau_y, eta_0, beta)),
        f"output.profile.reference.force={force}", f"output.profile.reference.yield_stress={tau_y}",
        f"output.profile.reference.eta_0={eta_0}", f"output.profile.reference.beta={beta}",
        "output.formats=[]", "output.interval=0.25",
        "hooks=" + ('[{"model":"particle_shifting"}]' if shifting else "[]"),
    ]
    if args.start == "steady":
        sets.append('bodies[0].velocity_profile={"shape":"reference"}')
    cmd = [os.path.join(args.build, "bin", "wcmps"), "run", "configs/poiseuille_bingham.json", "-o", out,
           "--overwrite", "--quiet", "--threads", str(args.threads)]
    for s in sets + args.set:
        cmd += ["--set", s]
    start = time.time()
    rc = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True).returncode
    wall = time.time() - start
    row = {"case": index + 1, "tau_y": tau_y, "eta_0": eta_0, "beta": beta, "f": force,
           "y0/h": tau_y / force / HALF_WIDTH, "shifting": "on" if shifting else "off", "rc": rc, "wall": wall}
    summary_path = os.path.join(out, "profile_summary.json")
    if os.path.exists(summary_path):
        s = json.load(open(summary_path))
        row["rmse_end"] = s["rmse_u_over_u0"]
        row["max_rmse_last_half"] = s.get("max_rmse_last_half")
    row["asymmetry"] = asymmetry(out)
    row["density_error"] = density_error(out)
    return row


def asymmetry(out):
    path = os.path.join(out, "profile_history.csv")
    if not os.path.exists(path):
        return None
    profiles = {}
    for r in csv.DictReader(open(path)):
        profiles.setdefault(float(r["t"]), []).append((float(r["y"]), float(r["u"])))
    worst = 0.0
    for bins in profiles.values():
        u = [v for _, v in sorted(bins)]
        worst = max(worst, max(abs(u[k] - u[-1 - k]) for k in range(len(u))) / U0)
    return worst


def density_error(out):
    path = os.path.join(out, "diagnostics.csv")
    if not os.path.exists(path):
        return None
    rows = [r for r in csv.DictReader(open(path)) if float(r["t"]) >= 0.5]
    return max((float(r["max_density_error"]) for r in rows), default=None)


def fmt(v, spec):
    return "-" if v is None else format(v, spec)


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("-b", "--build", default="build")
    p.add_argument("-o", "--out", default="runs/poiseuille_family")
    p.add_argument("-s", "--spacing", type=float, default=0.025)
    p.add_argument("-t", "--threads", type=int, default=1)
    p.add_argument("-T", "--t-end", type=float, default=10.0)
    p.add_argument("--shifting", choices=["on", "off", "both"], default="both")
    p.add_argument("--start", choices=["parabolic", "steady"], default="parabolic",
                   help="the initial profile: the Newtonian parabola with u0 (the flow then takes its own time to "
                        "reach steady state: scripts/poiseuille_transient.py) or the analytic steady profile")
    p.add_argument("--cases", default=",".join(str(i + 1) for i in range(len(CASES))))
    p.add_argument("--set", action="append", default=[], help="a further scene override KEY=VALUE (repeatable)")
    args = p.parse_args()
    os.chdir(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
    modes = {"on": [True], "off": [False], "both": [False, True]}[args.shifting]
    os.makedirs(args.out, exist_ok=True)
    print(f"d_p = {args.spacing}, t_end = {args.t_end}, u0 = {U0}, c0 = {10 * U0}, m = 200, eta_max = 1000, "
          f"start {args.start}"
          + "".join(f", {s}" for s in args.set))
    print("| case | tau_y | eta_0 | beta | f | y0/h | shifting | RMSE end | max RMSE last half | "
          "asymmetry / u0 | max density error | exit | wall [s] |")
    print("|---:|---:|---:|---:|---:|---:|:--|---:|---:|---:|---:|---:|---:|")
    for c in args.cases.split(","):
        for shifting in modes:
            r = run_case(args, int(c) - 1, shifting)
            print(f"| {r['case']} | {r['tau_y']} | {r['eta_0']} | {r['beta']} | {r['f']:.4g} | {r['y0/h']:.3f} | "
                  f"{r['shifting']} | {fmt(r.get('rmse_end'), '.4f')} | {fmt(r.get('max_rmse_last_half'), '.4f')} | "
                  f"{fmt(r['asymmetry'], '.4f')} | {fmt(r['density_error'], '.4f')} | {r['rc']} | {r['wall']:.0f} |",
                  flush=True)


if __name__ == "__main__":
    sys.exit(main())
