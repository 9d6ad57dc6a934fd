#!/usr/bin/python3
"""Writes scripts/report_fixtures/d1_synthetic/: a SYNTHETIC wcmps run folder, for testing
scripts/report.py only (no solver is run; nothing in it is a simulation result).

A D1-like column (l0 = 0.102 m, h0 = 0.061 m, docs/reference_data.md section 3) spreads, with a smooth
ramp in time, into a truncated trapezoidal deposit (flat top at 0.99 h0, toe at L_inf = 0.185 m,
area 2 % above the initial one); the kinetic energy is a bump that falls below 1 % of its peak
near T = 2.8. The files follow the formats of README.md's output table: resolved_scene.json,
front.csv, profiles/index.csv with profiles/surface_NNNNNN.csv, deposit.csv.

Usage: /usr/bin/python3 scripts/report_fixtures/make_d1_synthetic.py   (standard library only)
"""
import json
import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "d1_synthetic")
L0, H0, G, DL = 0.102, 0.061, 9.81, 0.002
L_INF, AREA_GROWTH, HEIGHT_LOSS = 0.185, 0.02, 0.01
KE_PEAK, T_MOVE = 1.2, 2.8          # J/m; the bump of kinetic energy lasts T_MOVE
T_END, DT_FRONT, DT_PROFILE = 6.0, 0.1, 0.5
TAU = math.sqrt(H0 / G)
RHO_B = 0.63 * 2500.0


def ramp(T):
    """0 before T = 0.2, 1 after T = 2.8, smooth between."""
    u = min(1.0, max(0.0, (T - 0.2) / 2.6))
    return u * u * (3 - 2 * u)


def shape(T):
    """(L, H, x_top, area ratio) of the trapezoidal body at T: area conserved up to AREA_GROWTH."""
    s = ramp(T)
    L = L0 + (L_INF - L0) * s
    H = H0 * (1 - HEIGHT_LOSS * s)
    r = 1 + AREA_GROWTH * s
    x_top = 2 * L0 * H0 * r / H - L
    return L, H, x_top, r


def kinetic_energy(T):
    if T < T_MOVE:
        return KE_PEAK * math.sin(math.pi * T / T_MOVE) ** 2 + 1e-4 * KE_PEAK * (T > 0)
    return 1e-4 * KE_PEAK * math.exp(-(T - T_MOVE))


def g6(x):
    return f"{x:.6g}"


def write(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as fh:
        fh.write(text)


def main():
    n_front = int(round(T_END / DT_FRONT))
    Ts = [k * DT_FRONT for k in range(n_front + 1)]
    rows = ["t,T,front,runout,height,bulk_particles,kinetic_energy"]
    for T in Ts:
        L, H, _, r = shape(T)
        rows.append(",".join([g6(T * TAU), g6(T), g6(L), g6((L - L0) / L0), g6(H),
                              str(int(round(r * L0 * H0 / DL ** 2))), g6(kinetic_energy(T))]))
    write(os.path.join(OUT, "front.csv"), "\n".join(rows) + "\n")

    # Stopped: the kinetic energy stays below 1 % of its peak from here on.
    peak = max(kinetic_energy(T) for T in Ts)
    T_stop = None
    for T in reversed(Ts):
        if kinetic_energy(T) >= 0.01 * peak:
            break
        T_stop = T

    # The front stopped: L within one spacing of its final value from here on, for at least half a
    # tau_c before the end (the solver's rule).
    L_final = shape(Ts[-1])[0]
    T_front = None
    for k in reversed(range(len(Ts))):
        if abs(shape(Ts[k])[0] - L_final) > DL:
            break
        T_front = Ts[k]
    assert T_front is not None and Ts[-1] - T_front >= 0.5

    index = ["file,t,T"]
    n_prof = int(round(T_END / DT_PROFILE))
    for k in range(n_prof + 1):
        T = k * DT_PROFILE
        L, H, x_top, _ = shape(T)
        lines = ["x,h"]
        for c in range(int(L / DL) + 1):
            x = (c + 0.5) * DL
            if x >= L:
                break
            h = H if x <= x_top else H * (L - x) / (L - x_top)
            h = min(H, max(0.5 * DL, h + 0.2 * DL * math.sin(1.7 * c + 3.1 * T)))  # particle-scale roughness
            lines.append(f"{g6(x)},{g6(h)}")
        name = f"surface_{k:06d}.csv"
        write(os.path.join(OUT, "profiles", name), "\n".join(lines) + "\n")
        index.append(f"{name},{g6(T * TAU)},{g6(T)}")
    write(os.path.join(OUT, "profiles", "index.csv"), "\n".join(index) + "\n")

    L, H, _, r = shape(T_END)
    a0 = L0 * H0
    deposit = ["t_end,t_stop,T_stop,t_front_stop,T_front_stop,L,runout,H,area,initial_area,area_ratio",
               ",".join([g6(T_END * TAU), g6(T_stop * TAU), g6(T_stop), g6(T_front * TAU), g6(T_front), g6(L),
                         g6((L - L0) / L0), g6(H),
                         g6(r * a0), g6(a0), g6(r)])]
    write(os.path.join(OUT, "deposit.csv"), "\n".join(deposit) + "\n")

    scene = {
        "description": "SYNTHETIC fixture for scripts/report.py (not a simulation): a D1-like column, "
                       "l0 = 0.102 m, h0 = 0.061 m, spreading to a truncated deposit",
        "dimension": 2,
        "particle_spacing": DL,
        "domain": {"min": [0.0, 0.0], "max": [0.4, 0.1]},
        "gravity": [0.0, -G],
        "time": {"t_end": float(g6(T_END * TAU))},
        "output": {"interval": float(g6(DT_FRONT * TAU)), "formats": ["vtu"],
                   "front": {"phase": "grains", "axis": "x", "link_over_spacing": 1.5, "origin": 0.0,
                             "base": 0.0, "l0": L0, "h0": H0, "stop_fraction": 0.01}},
        "run": {"scene": "configs/dry_collapse_d1.json", "command_line": "synthetic (make_d1_synthetic.py)",
                "version": "synthetic"},
    }
    write(os.path.join(OUT, "resolved_scene.json"), json.dumps(scene, indent=2) + "\n")
    write(os.path.join(OUT, "README.txt"),
          "SYNTHETIC run folder, for testing scripts/report.py only (tests/scripts/test_report.sh).\n"
          "No solver produced it and nothing in it is a simulation result: it is a D1-like column\n"
          "(l0 = 0.102 m, h0 = 0.061 m) spreading along a smooth ramp in time to a trapezoidal\n"
          f"deposit (L = {L_INF} m, H = {1 - HEIGHT_LOSS:g} h0, area +{AREA_GROWTH:.0%}), in the formats the solver\n"
          "writes (README.md, output table). Regenerate with\n"
          "  /usr/bin/python3 scripts/report_fixtures/make_d1_synthetic.py\n")
    print(f"wrote {OUT} (T_stop = {T_stop}, T_front_stop = {T_front})")


if __name__ == "__main__":
    main()
