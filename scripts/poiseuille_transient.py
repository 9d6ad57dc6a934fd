#!/usr/bin/python3
"""How long the viscoplastic Poiseuille family of docs/validation.md section 8 takes to reach its
steady state from the family's start (the Newtonian parabola with the centre-line velocity u0), solved
without particles: a 1-D finite-volume solve of rho du/dt = d/dy(eta(||E'||) du/dy) + f across the
channel (cell-centred, the walls no-slip at y = +-h, backward Euler in time with the viscosity lagged
and iterated twice a step), with the plugin's law: Eq. (H-B) regularised by Eq. (exponential)
(m = 200), capped at eta_max = 1000 and floored at eta_min = 1e-3 as the family's cases are, and
||E'|| = |du/dy| / 2 in simple shear.

Prints, for each case, the RMSE of u/u0 against the analytic steady profile at t = 5 and t = 10, its
largest value over [5, 10] (the family's measure), and the last output time at which it is above 0.01.
A shear-thinning case relaxes slowly: the tangent viscosity d tau / d gdot = beta eta is small near
the walls, so a beta = 0.3 flow is still far from steady at t = 5 whatever the particle method does.

Needs numpy: Debian's /usr/bin/python3 with python3-numpy (which python3-matplotlib brings).
Usage: scripts/poiseuille_transient.py [--cases 1,3,...] [-n CELLS] [--dt DT] [-T T_END]
"""
import argparse
import importlib.util
import math
import os
import sys

import numpy as np

_spec = importlib.util.spec_from_file_location(
    "poiseuille_family", os.path.join(os.path.dirname(os.path.abspath(__file__)), "poiseuille_family.py"))
family = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(family)

H = family.HALF_WIDTH
M = 200.0
ETA_MAX = 1000.0


def analytic(y, force, tau_y, eta_0, beta):
    """The steady profile (core/include/wcmps/measure/herschel_bulkley_poiseuille.hpp)."""
    k = eta_0 * 2 ** (1 - beta)
    q = (beta + 1) / beta
    a = np.maximum(np.abs(y), tau_y / force)
    c = beta / (force * (beta + 1) * k ** (1 / beta))
    return c * (max(force * H - tau_y, 0.0) ** q - np.maximum(force * a - tau_y, 0.0) ** q)


def viscosity(s, tau_y, eta_0, beta, eta_min):
    """Eq. (H-B) with Eq. (exponential), capped and floored (plugins/rheology/viscoplastic/regularisation.hpp)."""
    s = np.maximum(s, 1e-300)
    x = M * s
    factor = np.where(x < 1e-5, 0.5 * M * (1 - x / 2), -np.expm1(-x) / (2 * s))
    return np.clip(tau_y * factor + eta_0 * s ** (beta - 1), eta_min, ETA_MAX)


def tridiagonal(lower, diag, upper, rhs):
    """Thomas algorithm: lower[k] multiplies x[k-1], upper[k] x[k+1]."""
    n = len(diag)
    c, d = np.empty(n), np.empty(n)
    c[0], d[0] = upper[0] / diag[0], rhs[0] / diag[0]
    for k in range(1, n):
        m = diag[k] - lower[k] * c[k - 1]
        c[k] = upper[k] / m
        d[k] = (rhs[k] - lower[k] * d[k - 1]) / m
    for k in range(n - 2, -1, -1):
        d[k] -= c[k] * d[k + 1]
    return d


def relax(case, cells, dt, t_end, every=0.25):
    """[(t, RMSE of u/u0)] from the parabolic start, every `every` seconds."""
    tau_y, eta_0, beta = case
    force = family.force_for(tau_y, eta_0, beta)
    eta_min = 1e-3 if beta > 1 and tau_y == 0 else 0.0
    dy = 2 * H / cells
    y = -H + dy * (np.arange(cells) + 0.5)
    u = family.U0 * (1 - (y / H) ** 2)
    exact = analytic(y, force, tau_y, eta_0, beta)
    u0 = exact.max()
    history = [(0.0, math.sqrt(np.mean(((u - exact) / u0) ** 2)))]
    steps, stride = int(round(t_end / dt)), int(round(every / dt))
    c = dt / dy ** 2
    for n in range(1, steps + 1):
        new = u
        for _ in range(2):
            mirrored = np.concatenate([[-new[0]], new, [-new[-1]]])  # u = 0 on the walls
            eta = viscosity(np.abs(np.diff(mirrored)) / dy / 2, tau_y, eta_0, beta, eta_min)  # at the faces
            lower, upper = -c * eta[:-1], -c * eta[1:]
            diag = 1 - lower - upper
            diag[0] -= lower[0]
            diag[-1] -= upper[-1]
            new = tridiagonal(lower, diag, upper, u + dt * force)
        u = new
        if n % stride == 0:
            history.append((n * dt, math.sqrt(np.mean(((u - exact) / u0) ** 2))))
    return history


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--cases", default=",".join(str(i + 1) for i in range(len(family.CASES))))
    p.add_argument("-n", "--cells", type=int, default=200)
    p.add_argument("--dt", type=float, default=2e-3)
    p.add_argument("-T", "--t-end", type=float, default=10.0)
    args = p.parse_args()
    print(f"1-D solve: {args.cells} cells, dt = {args.dt}, from the parabola with u0 = {family.U0}")
    print("| case | tau_y | eta_0 | beta | RMSE t = 5 | RMSE t = 10 | max RMSE [5, 10] | last above 0.01 at t = |")
    print("|---:|---:|---:|---:|---:|---:|---:|---:|")
    for c in args.cases.split(","):
        case = family.CASES[int(c) - 1]
        h = relax(case, args.cells, args.dt, args.t_end)
        at = {round(t, 6): r for t, r in h}
        last_half = [r for t, r in h if t >= args.t_end / 2 - 1e-9]
        above = [t for t, r in h if r > 0.01]
        settled = "still above" if above and above[-1] >= h[-1][0] - 1e-9 else (f"{above[-1]:.2f}" if above else "-")
        print(f"| {c} | {case[0]} | {case[1]} | {case[2]} | {at.get(5.0, float('nan')):.4f} | "
              f"{h[-1][1]:.4f} | {max(last_half):.4f} | {settled} |", flush=True)


if __name__ == "__main__":
    sys.exit(main())
