#!/usr/bin/env python3
"""The effective pressure of a granular bed at rest against p' = phi_g (rho_g - rho_f) g (h_bed - y).

Reads OUT/resolved_scene.json and the last OUT/snapshots/*.csv of a run of a bed scene (e.g.
configs/submerged_bed.json with output.formats ["csv"] and output.fields ["effective_pressure"]).
h_bed is the top granular particle's centre plus dl/2. Prints the largest pointwise error and the
RMS over the lower three quarters (depth >= h_bed / 4), the error's range per row, and the EOS
pressure of the bottom rows against the overburden (docs/validation.md section 8).
Any python3; usage: bed_effective_pressure.py OUT [GRANULAR_PHASE]
"""
import csv
import glob
import json
import math
import os
import sys


def main():
    out = sys.argv[1]
    scene = json.load(open(os.path.join(out, "resolved_scene.json")))
    phases = {p["name"]: p for p in scene["phases"]}
    name = sys.argv[2] if len(sys.argv) > 2 else next(p["name"] for p in scene["phases"] if p["kind"] == "granular")
    bed = phases[name]
    fluid = phases[bed["pore_fluid"]]
    g = math.hypot(*scene["gravity"])
    dl = scene["particle_spacing"]
    drho = bed["phi0"] * (bed["grain_density"] - fluid["density"])
    rho_b = bed["phi0"] * bed["grain_density"] + (1 - bed["phi0"]) * fluid["density"]
    snapshot = sorted(glob.glob(os.path.join(out, "snapshots", "snapshot_*.csv")))[-1]
    rows = list(csv.DictReader(open(snapshot)))
    grains = [r for r in rows if r["phase"] == name]
    water = [r for r in rows if r["phase"] == bed["pore_fluid"]]
    h_bed = max(float(r["y"]) for r in grains) + dl / 2
    h_water = max(float(r["y"]) for r in water) + dl / 2 if water else h_bed
    errors, per_row, eos = [], {}, {}
    for r in grains:
        y = float(r["y"])
        exact = drho * g * (h_bed - y)
        e = (float(r["effective_pressure"]) - exact) / exact
        row = int(y // dl)
        per_row.setdefault(row, []).append(e)
        overburden = fluid["density"] * g * (h_water - h_bed) + rho_b * g * (h_bed - y)
        eos.setdefault(row, []).append(float(r["pressure"]) / overburden - 1)
        if h_bed - y >= 0.25 * h_bed:
            errors.append(e)
    print(f"{snapshot}: h_bed = {h_bed:.5g} m, {len(errors)} particles with depth >= h_bed / 4")
    print(f"  largest |error| {100 * max(abs(e) for e in errors):.2f} %, "
          f"RMS {100 * math.sqrt(sum(e * e for e in errors) / len(errors)):.2f} %")
    print("  error per row (min / max): " + " ".join(
        f"{k}:{100 * min(v):+.1f}/{100 * max(v):+.1f}%" for k, v in sorted(per_row.items())))
    print("  EOS pressure / overburden - 1, bottom rows: " + " ".join(
        f"{k}:{100 * sum(v) / len(v):+.1f}%" for k, v in sorted(eos.items())[:4]))


if __name__ == "__main__":
    main()
