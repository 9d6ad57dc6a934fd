#!/usr/bin/env python3
"""The 3-D dam break of wcmps beside DualSPHysics's on the same set-up (docs/peers.md, "3-D dam
break"): both reduced to one table, the front and the water heights at four gauges over time,
measured the same way; then the two tables compared.

usage:
  scripts/peer_dam_break.py dsph CASE_DIR --dp DP -o TABLE.csv
      DualSPHysics's particles (CASE_DIR/data/PartCsv_NNNN.csv, written with -sv:csv -csvsep:1;
      their times from CASE_DIR/RunPARTs.csv) reduced to the table; DP is the case's spacing. Its layout is wcmps's moved by
      dp/2 on every axis (bench/peers/dualsphysics/dam_break_3d_Def.xml): taken off here.
  scripts/peer_dam_break.py wcmps RUN_DIR -o TABLE.csv
      a wcmps run with output.front (front.csv, profiles/) reduced to the same table.
  scripts/peer_dam_break.py gap (dsph CASE_DIR --dp DP | wcmps RUN_DIR) [--from T0 --to T1]
      under the flow at each gauge: the bottom of its lowest particle (centre minus dl/2) above
      the floor, and its particles per unit width, averaged over the parts from T0 to T1
      (1 to 2 by default); a wcmps run needs output.formats "csv" (snapshots/) and output.front.
  scripts/peer_dam_break.py rows RUN_3D RUN_2D
      the front of each row of particles across the width of a 3-D wcmps run (its CSV snapshots
      and front.csv), the foremost, the median and the rearmost, against the front of RUN_2D
      (its front.csv, linear in t), in spacings, at each snapshot.
  scripts/peer_dam_break.py compare A.csv B.csv --dl DL [--tmax T]
      |A - B| of the front and of each gauge's height at T = t sqrt(2 g / L) = 0.2, 0.3, ...,
      linear between rows, in spacings DL, with the largest of each.

The measures are those of wcmps's collapse recorder (measure/front_tracker.hpp,
surface_profile.hpp): the main body is the largest cluster of water particles linked by chains
closer than 1.5 dl; the front is its foremost centre plus dl/2; the height at a gauge x_g is the
top (centre plus dl/2, above the floor) of its highest particle with x in [x_g - dl, x_g + dl),
0 where it has none. Gauges at x = 0.05 m (in the column), 0.1 m (the dam), 0.15 and 0.2 m.
Any python3 (standard library only)."""
import argparse
import csv
import glob
import math
import os
import re
import sys

L, G = 0.1, 9.81
GAUGES = (0.05, 0.1, 0.15, 0.2)
COLUMNS = ["t", "T", "front"] + [f"h_{x:.2f}" for x in GAUGES]


def fail(message):
    sys.exit(f"peer_dam_break.py: {message}")


def main_body(points, link):
    """The largest cluster of points linked by chains of pairs closer than link (union-find on a grid)."""
    parent = list(range(len(points)))

    def find(i):
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    cells = {}
    for i, p in enumerate(points):
        cells.setdefault(tuple(math.floor(c / link) for c in p), []).append(i)
    link2 = link * link
    for (cx, cy, cz), members in cells.items():
        for dx in (-1, 0, 1):
            for dy in (-1, 0, 1):
                for dz in (-1, 0, 1):
                    other = cells.get((cx + dx, cy + dy, cz + dz))
                    if not other:
                        continue
                    for i in members:
                        pi = points[i]
                        for j in other:
                            if j <= i:
                                continue
                            pj = points[j]
                            if (pi[0] - pj[0]) ** 2 + (pi[1] - pj[1]) ** 2 + (pi[2] - pj[2]) ** 2 < link2:
                                a, b = find(i), find(j)
                                if a != b:
                                    parent[max(a, b)] = min(a, b)
    size = {}
    for i in range(len(points)):
        r = find(i)
        size[r] = size.get(r, 0) + 1
    main = max(size, key=size.get)
    return [points[i] for i in range(len(points)) if find(i) == main]


def measure(points, dl):
    """(front, heights at the gauges) of the main body, the floor at z = 0 and the back wall at x = 0."""
    body = main_body(points, 1.5 * dl)
    front = max(p[0] for p in body) + 0.5 * dl
    heights = []
    for xg in GAUGES:
        tops = [p[2] + 0.5 * dl for p in body if xg - dl <= p[0] < xg + dl]
        heights.append(max(tops) if tops else 0.0)
    return front, heights


def read_dsph_part(path, dp):
    """Fluid positions (Type 3) of one DualSPHysics CSV part, moved back by dp/2 onto wcmps's layout."""
    with open(path, newline="") as f:
        rows = csv.reader(f)
        header = [h.strip() for h in next(rows, [])]
        try:
            ix, iy, iz, itype = (header.index(h) for h in ("Pos.x [m]", "Pos.y [m]", "Pos.z [m]", "Type"))
        except ValueError:
            fail(f"{path}: expected the columns Pos.x [m], Pos.y [m], Pos.z [m] and Type (-sv:csv -csvsep:1)")
        return [
            (float(r[ix]) - 0.5 * dp, float(r[iy]) - 0.5 * dp, float(r[iz]) - 0.5 * dp)
            for r in rows
            if len(r) > itype and r[itype].strip() == "3"
        ]


def dsph_times(case_dir):
    """{part: t} from a DualSPHysics run folder's RunPARTs.csv."""
    times = {}
    try:
        with open(os.path.join(case_dir, "RunPARTs.csv"), newline="") as f:
            for r in csv.DictReader(f, delimiter=";"):
                if not r["Part"].startswith("#"):  # the file ends with comment lines
                    times[int(r["Part"])] = float(r["TimeStep [s]"])
    except (OSError, KeyError, ValueError) as e:
        fail(f"{case_dir}/RunPARTs.csv: cannot be read as DualSPHysics's list of parts ({e})")
    return times


def run_spacing(run):
    """The particle spacing of a wcmps run folder (its resolved_scene.json)."""
    try:
        with open(os.path.join(run, "resolved_scene.json")) as f:
            m = re.search(r'"particle_spacing"\s*:\s*([-0-9.eE+]+)', f.read())
    except OSError as e:
        fail(f"{run}/resolved_scene.json: cannot be read: {e.strerror}")
    if not m:
        fail(f"{run}/resolved_scene.json: no particle_spacing")
    return float(m.group(1))


def reduce_dsph(case_dir, dp):
    """The table of a DualSPHysics run folder: data/PartCsv_NNNN.csv, their times from RunPARTs.csv."""
    times = dsph_times(case_dir)
    files = sorted(glob.glob(os.path.join(case_dir, "data", "PartCsv_*.csv")))
    if not files:
        fail(f"{case_dir}/data: no PartCsv_*.csv (run DualSPHysics with -sv:csv)")
    rows = []
    for path in files:
        part = int(re.search(r"PartCsv_(\d+)\.csv$", path).group(1))
        if part not in times:
            fail(f"{path}: part {part} is not in RunPARTs.csv")
        points = read_dsph_part(path, dp)
        if not points:
            fail(f"{path}: no fluid particles")
        front, heights = measure(points, dp)
        t = times[part]
        rows.append([t, t * math.sqrt(2 * G / L), front] + heights)
    return rows


def reduce_wcmps(run):
    def table(path):
        try:
            with open(path, newline="") as f:
                return list(csv.DictReader(f))
        except OSError as e:
            fail(f"{path}: cannot be read: {e.strerror} (does the run have output.front?)")

    fronts = table(os.path.join(run, "front.csv"))
    index = table(os.path.join(run, "profiles", "index.csv"))
    if len(fronts) != len(index):
        fail(f"{run}: front.csv has {len(fronts)} rows and profiles/index.csv {len(index)}")
    dl = run_spacing(run)
    rows = []
    for fr, ix in zip(fronts, index):
        profile = [(float(r["x"]), float(r["h"])) for r in table(os.path.join(run, "profiles", ix["file"]))]
        heights = []
        for xg in GAUGES:
            # columns [k dl, (k+1) dl) from the back wall: those inside [x_g - dl, x_g + dl)
            tops = [h for x, h in profile if abs(x - xg) < dl]
            heights.append(max(tops) if tops else 0.0)
        t = float(fr["t"])
        rows.append([t, t * math.sqrt(2 * G / L), float(fr["front"])] + heights)
    return rows


def wcmps_snapshots(run):
    """(t, water positions as (x, y, z), dl) of each CSV snapshot of a wcmps run, 2-D or 3-D."""
    dl = run_spacing(run)
    # snapshot_K is the K-th output, as is front.csv's K-th row (the recorder writes at every output)
    with open(os.path.join(run, "front.csv"), newline="") as f:
        times = [float(r["t"]) for r in csv.DictReader(f)]
    for path in sorted(glob.glob(os.path.join(run, "snapshots", "snapshot_*.csv"))):
        k = int(re.search(r"snapshot_(\d+)\.csv$", path).group(1))
        if k >= len(times):
            fail(f"{path}: output {k}, but {run}/front.csv has {len(times)} rows")
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
        three = "z" in rows[0]
        pts = [
            (float(r["x"]), float(r["y"]) if three else 0.0, float(r["z"] if three else r["y"]))
            for r in rows
            if r["kind"] == "0"
        ]
        yield times[k], pts, dl, three


def gap(source, where, dp, t_from, t_to):
    if source == "dsph":
        times = dsph_times(where)
        parts = (
            (times[int(re.search(r"PartCsv_(\d+)", p).group(1))], read_dsph_part(p, dp), dp, True)
            for p in sorted(glob.glob(os.path.join(where, "data", "PartCsv_*.csv")))
        )
        width = 0.1
    else:
        parts = wcmps_snapshots(where)
        width = None
    sums = [[0.0, 0.0, 0] for _ in GAUGES]
    for t, pts, dl, three in parts:
        T = t * math.sqrt(2 * G / L)
        if not t_from <= T <= t_to:
            continue
        body = main_body(pts, 1.5 * dl)
        per_width = (width if three and width else (0.1 if three else dl)) / dl
        for k, xg in enumerate(GAUGES):
            col = [p[2] for p in body if xg - dl <= p[0] < xg + dl]
            if col:
                sums[k][0] += min(col) - 0.5 * dl
                sums[k][1] += len(col) / per_width
                sums[k][2] += 1
    print(f"T in [{t_from}, {t_to}]: gauge, parts with water, mean gap under the lowest particle [m], mean particles per spacing of width")
    for xg, (g, n, c) in zip(GAUGES, sums):
        print(f"x = {xg:.2f}: {c:3d}  " + (f"{g / c:.4f}  {n / c:.1f}" if c else "-"))


def row_fronts(run3d, run2d):
    with open(os.path.join(run2d, "front.csv"), newline="") as f:
        flat = [(float(r["t"]), float(r["front"])) for r in csv.DictReader(f)]

    def at(t):
        for (t0, f0), (t1, f1) in zip(flat, flat[1:]):
            if t1 >= t:
                return f0 + (f1 - f0) * (t - t0) / (t1 - t0)
        fail(f"{run2d}/front.csv ends at t = {flat[-1][0]}, before {t}")

    print("T      rows   foremost  median  rearmost   (row front - 2-D front, in spacings)")
    for t, pts, dl, three in wcmps_snapshots(run3d):
        if not three:
            fail(f"{run3d}: a 2-D run; rows needs a 3-D one")
        if t <= 0:
            continue
        fronts = {}
        for x, y, _ in main_body(pts, 1.5 * dl):
            k = round(y / dl - 0.5)  # the lattice row (k + 1/2) dl across the width
            fronts[k] = max(fronts.get(k, -math.inf), x + 0.5 * dl)
        fr = sorted(fronts.values())
        ref = at(t)
        print(
            f"{t * math.sqrt(2 * G / L):5.2f}  {len(fr):4d}  {(fr[-1] - ref) / dl:9.2f}  {(fr[len(fr) // 2] - ref) / dl:6.2f}"
            f"  {(fr[0] - ref) / dl:8.2f}"
        )


def write(rows, path):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(COLUMNS)
        for r in rows:
            w.writerow([f"{v:.6g}" for v in r])


def read(path):
    try:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        fail(f"{path}: cannot be read: {e.strerror}")
    if not rows or any(c not in rows[0] for c in COLUMNS):
        fail(f"{path}: expected the columns {', '.join(COLUMNS)}")
    return [[float(r[c]) for c in COLUMNS] for r in rows]


def at(rows, T, column):
    for r0, r1 in zip(rows, rows[1:]):
        if r1[1] >= T:
            return r0[column] + (r1[column] - r0[column]) * (T - r0[1]) / (r1[1] - r0[1])
    fail(f"no row at T = {T} (the table ends at T = {rows[-1][1]:.3f})")


def compare(a_path, b_path, dl, tmax):
    a, b = read(a_path), read(b_path)
    names = COLUMNS[2:]
    print("T     " + "  ".join(f"{n:>14}" for n in names) + "   (A - B in spacings)")
    worst = [0.0] * len(names)
    k = 2
    while 0.1 * k <= tmax + 1e-9:
        T = 0.1 * k
        diffs = [(at(a, T, 2 + c) - at(b, T, 2 + c)) / dl for c in range(len(names))]
        worst = [max(w, abs(d)) for w, d in zip(worst, diffs)]
        print(f"{T:4.1f}  " + "  ".join(f"{d:14.2f}" for d in diffs))
        k += 1
    print("max   " + "  ".join(f"{w:14.2f}" for w in worst))


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = p.add_subparsers(dest="what", required=True)
    d = sub.add_parser("dsph")
    d.add_argument("case")
    d.add_argument("--dp", type=float, required=True)
    d.add_argument("-o", required=True)
    w = sub.add_parser("wcmps")
    w.add_argument("run")
    w.add_argument("-o", required=True)
    g = sub.add_parser("gap")
    g.add_argument("source", choices=["dsph", "wcmps"])
    g.add_argument("where")
    g.add_argument("--dp", type=float, default=0.0, help="the DualSPHysics case's spacing [m]")
    g.add_argument("--from", dest="t_from", type=float, default=1.0)
    g.add_argument("--to", dest="t_to", type=float, default=2.0)
    rw = sub.add_parser("rows")
    rw.add_argument("run3d")
    rw.add_argument("run2d")
    c = sub.add_parser("compare")
    c.add_argument("a")
    c.add_argument("b")
    c.add_argument("--dl", type=float, required=True)
    c.add_argument("--tmax", type=float, default=2.0)
    o = p.parse_args()
    if o.what == "dsph":
        write(reduce_dsph(o.case, o.dp), o.o)
    elif o.what == "wcmps":
        write(reduce_wcmps(o.run), o.o)
    elif o.what == "rows":
        row_fronts(o.run3d, o.run2d)
    elif o.what == "gap":
        if o.source == "dsph" and o.dp <= 0:
            fail("gap dsph needs --dp, the case's spacing")
        gap(o.source, o.where, o.dp, o.t_from, o.t_to)
    else:
        compare(o.a, o.b, o.dl, o.tmax)


if __name__ == "__main__":
    main()
