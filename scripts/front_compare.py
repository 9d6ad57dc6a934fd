#!/usr/bin/env python3
"""Two dam-break fronts side by side (docs/validation.md, "3-D dam break"): front.csv of run A
(say the 3-D slab) and of run B (the 2-D dam break at the same spacing), and optionally of run C
(the 2-D one at half the spacing), at T = t sqrt(2 g / L) from 0.2 to T_MAX every 0.1, linear
between outputs. Prints |A - B| and |B - C| in spacings, and the largest of each.

usage: scripts/front_compare.py A_OUT B_OUT [C_OUT] [--dl 0.01] [--L 0.1] [--tmax 2.9]
Any python3 (standard library only)."""
import argparse
import csv
import math
import os


def front(folder, L):
    rows = []
    with open(os.path.join(folder, "front.csv")) as f:
        for r in csv.DictReader(f):
            rows.append((float(r["t"]) * math.sqrt(2 * 9.81 / L), float(r["front"])))
    return rows


def at(rows, T):
    for (T0, f0), (T1, f1) in zip(rows, rows[1:]):
        if T1 >= T:
            return f0 + (f1 - f0) * (T - T0) / (T1 - T0)
    raise SystemExit(f"no front at T = {T} (the run ends at T = {rows[-1][0]:.3f})")


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("a")
    p.add_argument("b")
    p.add_argument("c", nargs="?")
    p.add_argument("--dl", type=float, default=0.01, help="the spacing of A and B [m]")
    p.add_argument("--L", type=float, default=0.1, help="the column's length [m]")
    p.add_argument("--tmax", type=float, default=2.9)
    o = p.parse_args()
    a, b = front(o.a, o.L), front(o.b, o.L)
    c = front(o.c, o.L) if o.c else None
    print("T | front A [m] | front B [m] | |A - B| [dl]" + (" | front C [m] | |B - C| [dl]" if c else ""))
    worst_ab = worst_bc = 0.0
    for k in range(2, int(round(o.tmax * 10)) + 1):
        T = k / 10
        fa, fb = at(a, T), at(b, T)
        d = abs(fa - fb) / o.dl
        worst_ab = max(worst_ab, d)
        line = f"{T:.1f} | {fa:.4f} | {fb:.4f} | {d:.2f}"
        if c:
            fc = at(c, T)
            worst_bc = max(worst_bc, abs(fb - fc) / o.dl)
            line += f" | {fc:.4f} | {abs(fb - fc) / o.dl:.2f}"
        print(line)
    print(f"largest |A - B|: {worst_ab:.2f} dl" + (f"; largest |B - C|: {worst_bc:.2f} dl" if c else ""))


if __name__ == "__main__":
    main()
