#!/usr/bin/python3
"""How long the inclined mu(I) flow of configs/incline_mu_i.json takes to reach Bagnold's profile
from rest, solved without particles (docs/validation.md section 8, "The inclined mu(I) flow"):
a 1-D finite-volume solve of rho_b du/dt = d/dz(eta du/dz) + rho_b g sin(theta) across the layer
(cell-centred; no slip on the bed z = 0, no stress at the surface z = h; backward Euler with the
viscosity lagged and iterated twice a step), with the plugin's law (plugins/rheology/mu_i):
eta = min(eta_max, mu(I) p' (1 - exp(-m s)) / (2 s)), s = |du/dz| / 2, I = 2 s d / sqrt(p' / rho_g),
and the static effective pressure along the bed's normal, p' = rho_b g cos(theta) (h - z).

Prints the surface velocity as a share of Bagnold's u(h) over time and the RMSE of u/u(h) against
Bagnold's profile. Reads the scene's rheology, gravity and layer from the config (or --scene).
Needs numpy: Debian's /usr/bin/python3 with python3-numpy (which python3-matplotlib brings).
Usage: scripts/incline_transient.py [--scene FILE] [-n CELLS] [--dt DT] [-T T_END] [--every S]
"""
import argparse
import importlib.util
import json
import math
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
_spec = importlib.util.spec_from_file_location("poiseuille_transient", os.path.join(HERE, "poiseuille_transient.py"))
_poiseuille = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(_poiseuille)
tridiagonal = _poiseuille.tridiagonal  # the Thomas algorithm of the channel's solve


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--scene", default=os.path.join(HERE, "..", "configs", "incline_mu_i.json"))
    p.add_argument("-n", "--cells", type=int, default=100)
    p.add_argument("--dt", type=float, default=1e-4)
    p.add_argument("-T", "--t-end", type=float, default=8.0)
    p.add_argument("--every", type=float, default=0.5)
    args = p.parse_args()
    scene = json.load(open(args.scene))
    law = scene["phases"][0]["rheology"]
    phase = scene["phases"][0]
    phi, rho_g = phase["phi0"], phase["grain_density"]
    rho_b = phi * rho_g
    gx, gy = scene["gravity"][0], scene["gravity"][1]
    g, theta = math.hypot(gx, gy), math.atan2(abs(gx), abs(gy))
    body = scene["bodies"][0]
    h = body["max"][1] - body["min"][1]
    mu_s, mu_2, i0, d = law["mu_s"], law["mu_2"], law["I0"], law["grain_diameter"]
    m, eta_max, eta_0 = law.get("m", 50.0), law["eta_max"], law.get("eta_0", 0.0)
    tan = math.tan(theta)
    inertial = i0 * (tan - mu_s) / (mu_2 - tan)
    dz = h / args.cells
    z = dz * (np.arange(args.cells) + 0.5)
    faces = dz * np.arange(1, args.cells)  # interior faces
    bagnold = 2 / 3 * inertial / d * math.sqrt(phi * g * math.cos(theta)) * (h ** 1.5 - (h - z) ** 1.5)
    surface = 2 / 3 * inertial / d * math.sqrt(phi * g * math.cos(theta)) * h ** 1.5
    p_faces = rho_b * g * math.cos(theta) * (h - np.concatenate([[0.0], faces]))  # bed face and interior faces

    def viscosity(s):
        s = np.maximum(s, 1e-300)
        shear = 2 * s * d
        i0_over_i = i0 * np.sqrt(p_faces / rho_g) / shear
        mu = mu_s + (mu_2 - mu_s) / (1 + i0_over_i)
        x = m * s
        factor = np.where(x < 1e-5, 0.5 * m * (1 - x / 2), -np.expm1(-x) / (2 * s))
        return np.minimum(eta_max, eta_0 + mu * p_faces * factor)

    print(f"theta = {math.degrees(theta):.2f} deg, I = {inertial:.4f}, Bagnold u(h) = {surface:.4f} m/s; "
          f"{args.cells} cells, dt = {args.dt}")
    u = np.zeros(args.cells)
    c = args.dt / (rho_b * dz ** 2)
    steps, stride = int(round(args.t_end / args.dt)), int(round(args.every / args.dt))
    for n in range(1, steps + 1):
        new = u
        for _ in range(2):
            grad = np.diff(np.concatenate([[-new[0]], new]))  # the bed face (u = 0 there) and interior faces
            eta = viscosity(np.abs(grad) / dz / 2)
            lower = np.concatenate([[0.0], -c * eta[1:]])
            upper = np.concatenate([-c * eta[1:], [0.0]])  # no stress at the surface
            diag = 1 - lower - upper
            diag[0] += 2 * c * eta[0]  # the bed: u = 0 half a cell below the first centre
            new = tridiagonal(lower, diag, upper, u + args.dt * g * math.sin(theta))
        u = new
        if n % stride == 0:
            rmse = math.sqrt(np.mean(((u - bagnold) / surface) ** 2))
            print(f"t = {n * args.dt:6.2f} s  surface u = {u[-1]:.4f} m/s = {u[-1] / surface:.3f} of Bagnold's"
                  f"  RMSE of u/u(h) {rmse:.4f}", flush=True)


if __name__ == "__main__":
    sys.exit(main())
