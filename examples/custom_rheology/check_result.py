#!/usr/bin/env python3
"""Checks a run of examples/custom_rheology/scene.json against the Cross law (any python3).

1. The law itself: at every fluid particle of the last snapshot, the viscosity the run wrote is
   eta_inf + (eta_0 - eta_inf) / (1 + (K gdot)^n) of the strain rate it wrote (gdot = 2 ||E'||),
   to 1e-12 relative: the plugin was loaded and evaluated for every particle.
2. The flow: the velocity profile (profile.csv) against the steady plane Poiseuille flow of the
   same law, from the momentum balance |tau(y)| = f |y| between walls at y = +-h: the shear rate
   gdot(y) solves eta(gdot) gdot = f |y| (monotone in gdot for these parameters), and
   u(y) = integral from |y| to h of gdot. The RMS of (u - u_exact) / u_exact(0) over the bins must
   be at most TOLERANCE = 0.01, the accuracy the paper reports for its viscoplastic Poiseuille
   flows (RMSE of u/u0 0.005 to 0.008). Measured (this script on the scene as shipped): 0.0042 at
   dl = 0.025, 0.0040 at dl = 0.0125 (--set particle_spacing=0.0125): not a discretisation error
   that shrinks with dl, but the bias of the strain rate of Eq. (srt) on rows of particles that
   slide past each other (the shear rate comes out 2 to 4 % low between the centre and the walls),
   which a Newtonian fluid does not feel (configs/poiseuille_newtonian.json, the same channel:
   0.0003).
Usage: check_result.py RUN_FOLDER    (exit 0: both hold; 1: a check failed, with the figures)
"""
import csv
import json
import math
import os
import sys

TOLERANCE = 0.01


def main(out):
    scene = json.load(open(os.path.join(out, "resolved_scene.json")))
    law = scene["phases"][0]["rheology"]
    eta0, etainf, k, n = law["eta_0"], law["eta_inf"], law["time_constant"], law["rate_index"]
    f = scene["gravity"][0] * scene["phases"][0]["density"]
    h = 0.5

    def eta(gdot):
        return etainf + (eta0 - etainf) / (1 + (k * gdot) ** n)

    ok = True
    snaps = sorted(os.listdir(os.path.join(out, "snapshots")))
    rows = list(csv.DictReader(open(os.path.join(out, "snapshots", snaps[-1]))))
    worst, count = 0.0, 0
    for r in rows:
        if r["phase"] != "fluid":
            continue
        expected = eta(2 * float(r["strain_rate"]))
        worst = max(worst, abs(float(r["viscosity"]) - expected) / expected)
        count += 1
    print(f"law: {count} fluid particles, largest relative difference of eta from the Cross law {worst:.2e}")
    if count == 0 or worst > 1e-12:
        ok = False

    def shear_rate(tau):  # eta(g) g = tau, by bisection
        lo, hi = 0.0, max(1.0, tau / etainf if etainf > 0 else tau)
        while eta(hi) * hi < tau:
            hi *= 2
        for _ in range(200):
            mid = 0.5 * (lo + hi)
            if eta(mid) * mid < tau:
                lo = mid
            else:
                hi = mid
        return 0.5 * (lo + hi)

    def u_exact(y, steps=2000):  # the integral of gdot from |y| to h, Simpson's rule
        a, b = abs(y), h
        if b - a <= 0:
            return 0.0
        dy = (b - a) / steps
        s = shear_rate(f * a) + shear_rate(f * b)
        for i in range(1, steps):
            s += (4 if i % 2 else 2) * shear_rate(f * (a + i * dy))
        return s * dy / 3

    u0 = u_exact(0.0)
    profile = list(csv.DictReader(open(os.path.join(out, "profile.csv"))))
    sq = [((float(p["u"]) - u_exact(float(p["y"]))) / u0) ** 2 for p in profile]
    rmse = math.sqrt(sum(sq) / len(sq))
    print(f"flow: {len(sq)} bins, u_exact(0) = {u0:.5f} (Newtonian eta_0: {f * h * h / (2 * eta0):.5f}), "
          f"RMSE of u/u0 {rmse:.4f} (tolerance {TOLERANCE})")
    if not rmse <= TOLERANCE:
        ok = False
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
