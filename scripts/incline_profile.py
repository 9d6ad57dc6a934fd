#!/usr/bin/env python3
"""The inclined mu(I) flow of configs/incline_mu_i.json against Bagnold's profile
(docs/validation.md section 8, "The inclined mu(I) flow").

Reads OUT/resolved_scene.json (the mu(I) constants, phi0, gravity, the layer's body) and
OUT/profile_history.csv; prints the surface velocity over time as a share of Bagnold's
u(h) = (2/3) (I/d) sqrt(phi g cos theta) h^1.5, I = I0 (tan theta - mu_s) / (mu_2 - tan theta),
and the last profile against u(z) with its RMSE of u / u(h). The bed is the body's lower face, the
slope theta = atan(|g_x| / |g_y|) (the domain along the slope).
Any python3; usage: incline_profile.py OUT [EVERY]  (EVERY: print every k-th output, default 4)
"""
import csv
import json
import math
import os
import sys


def main():
    out = sys.argv[1]
    every = int(sys.argv[2]) if len(sys.argv) > 2 else 4
    scene = json.load(open(os.path.join(out, "resolved_scene.json")))
    law = scene["phases"][0]["rheology"]
    phi = scene["phases"][0]["phi0"]
    gx, gy = scene["gravity"][0], scene["gravity"][1]
    g, theta = math.hypot(gx, gy), math.atan2(abs(gx), abs(gy))
    body = scene["bodies"][0]
    bed, h = body["min"][1], body["max"][1] - body["min"][1]
    t = math.tan(theta)
    inertial = law["I0"] * (t - law["mu_s"]) / (law["mu_2"] - t)
    scale = 2.0 / 3.0 * inertial / law["grain_diameter"] * math.sqrt(phi * g * math.cos(theta))

    def bagnold(z):
        z = min(max(z, 0.0), h)
        return scale * (h ** 1.5 - (h - z) ** 1.5)

    us = bagnold(h)
    print(f"theta = {math.degrees(theta):.2f} deg, I = {inertial:.4f}, Bagnold u(h) = {us:.4f} m/s")
    profiles = {}
    for r in csv.DictReader(open(os.path.join(out, "profile_history.csv"))):
        z = float(r["y"]) - bed
        if z > 0 and int(r["count"]) > 0:
            profiles.setdefault(float(r["t"]), []).append((z, float(r["u"])))
    times = sorted(profiles)
    for k, time in enumerate(times):
        if k % every == 0 or k == len(times) - 1:
            top = max(profiles[time])[1]
            print(f"t = {time:6.2f} s  surface u = {top:.4f} m/s  = {top / us:.3f} of Bagnold's")
    last = sorted(profiles[times[-1]])
    rmse = math.sqrt(sum(((u - bagnold(z)) / us) ** 2 for z, u in last) / len(last))
    print(f"last profile (t = {times[-1]:.3g} s): RMSE of u/u(h) = {rmse:.4f}")
    print("     z [m]    u [m/s]  Bagnold   ratio")
    for z, u in last:
        print(f"  {z:.5f}  {u:8.4f}  {bagnold(z):8.4f}  {u / bagnold(z):6.3f}")


if __name__ == "__main__":
    sys.exit(main())
