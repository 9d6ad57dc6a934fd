#!/usr/bin/env bash
# Tests scripts/peer_dam_break.py on folders written here. A DualSPHysics case (RunPARTs.csv and
# two CSV parts: boundary particles, a 10 x 2 x 20 block of water at dp = 0.01 m on GenCase's
# layout, dp/2 off wcmps's, and one splash far ahead) and a wcmps run (front.csv, profiles/) of the
# same block. Checks: the front (the main body only, the splash left out) and the gauge heights
# of each reduction, the times, the comparison of the two (zero, then half a spacing with the
# front moved), and the errors for a missing part list and a missing profile index.
# Usage: tests/scripts/test_peer_dam_break.sh   (PYTHON=... to use another interpreter)
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
python="${PYTHON:-python3}"
script="$root/scripts/peer_dam_break.py"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
ok() { echo "ok: $*"; }

"$python" - "$tmp" <<'EOF'
import os, sys
tmp = sys.argv[1]
case = os.path.join(tmp, "case")
os.makedirs(os.path.join(case, "data"))
with open(os.path.join(case, "RunPARTs.csv"), "w") as f:
    f.write("Part;TimeStep [s];Steps;NpSave\n0;0;0;1,000\n1;0.0101;37;1,000\n# Part: the part's number.\n")
for part, shift in ((0, 0.0), (1, 0.01)):
    with open(os.path.join(case, "data", f"PartCsv_{part:04d}.csv"), "w") as f:
        f.write("Pos.x [m],Pos.y [m],Pos.z [m],Idp,Vel.x [m/s],Vel.y [m/s],Vel.z [m/s],Rho [kg/m^3],Type,\n")
        f.write("  0.0000000E+00,  0.0000000E+00,  0.0000000E+00,0,0,0,0,1000,0,\n")  # a boundary particle
        n = 1
        for i in range(10):
            for j in range(2):
                for k in range(20):
                    # GenCase's layout: wcmps's (k + 1/2) dp moved by dp/2
                    x, y, z = (i + 1) * 0.01 + shift, (j + 1) * 0.01, (k + 1) * 0.01
                    f.write(f"{x:.7E},{y:.7E},{z:.7E},{n},0,0,0,1000,3,\n")
                    n += 1
        f.write(f"{0.4:.7E},{0.01:.7E},{0.01:.7E},{n},0,0,0,1000,3,\n")  # a splash: not the main body
run = os.path.join(tmp, "run")
os.makedirs(os.path.join(run, "profiles"))
with open(os.path.join(run, "resolved_scene.json"), "w") as f:
    f.write('{"dimension": 3, "particle_spacing": 0.01}\n')
with open(os.path.join(run, "front.csv"), "w") as f:
    f.write("t,T,front,runout,height,bulk_particles,kinetic_energy\n0,0,0.1,0,0.2,400,0\n0.0101,0.1,0.11,0.1,0.2,400,1\n")
with open(os.path.join(run, "profiles", "index.csv"), "w") as f:
    f.write("file,t,T\nsurface_000000.csv,0,0\nsurface_000001.csv,0.0101,0.1\n")
for part, shift in ((0, 0), (1, 1)):
    with open(os.path.join(run, "profiles", f"surface_{part:06d}.csv"), "w") as f:
        f.write("x,h,h_smooth\n")
        for i in range(10):
            f.write(f"{(i + shift + 0.5) * 0.01},0.2,0.2\n")
EOF

"$python" "$script" dsph "$tmp/case" --dp 0.01 -o "$tmp/dsph.csv"
"$python" "$script" wcmps "$tmp/run" -o "$tmp/wcmps.csv"
check_row() {  # FILE ROW EXPECTED: the row (1 = the first after the header), to 6 significant digits
  local got
  got="$(sed -n "$(($2 + 1))p" "$1" | tr -d "\r")"
  [ "$got" = "$3" ] && ok "$(basename "$1") row $2: $got" || fail "$(basename "$1") row $2: expected $3, got $got"
}
# front 0.1 (10 columns of 0.01 from the wall), the splash at 0.4 left out; heights 0.2 at the
# gauges the block reaches (0.05, and 0.1 through its last column at 0.095), 0 beyond
check_row "$tmp/dsph.csv" 1 "0,0,0.1,0.2,0.2,0,0"
check_row "$tmp/dsph.csv" 2 "0.0101,0.141472,0.11,0.2,0.2,0,0"
check_row "$tmp/wcmps.csv" 1 "0,0,0.1,0.2,0.2,0,0"
check_row "$tmp/wcmps.csv" 2 "0.0101,0.141472,0.11,0.2,0.2,0,0"

# the two tables compared at T = 0.2 and beyond need rows there: extend both by a copy at t = 0.02
for f in dsph wcmps; do echo "0.02,0.280152,0.115,0.2,0.2,0,0" >> "$tmp/$f.csv"; done
out="$("$python" "$script" compare "$tmp/wcmps.csv" "$tmp/dsph.csv" --dl 0.01 --tmax 0.2)"
printf '%s\n' "$out" | grep -q '^max  *0.00  *0.00  *0.00  *0.00  *0.00$' && ok "the same tables differ by 0" ||
  fail "expected a max row of zeros: $out"
sed -i 's/^0.02,0.280152,0.115,/0.02,0.280152,0.12,/' "$tmp/wcmps.csv"  # wcmps's front 5 mm ahead at t = 0.02
out="$("$python" "$script" compare "$tmp/wcmps.csv" "$tmp/dsph.csv" --dl 0.01 --tmax 0.2)"
# at T = 0.2, between t = 0.0101 (T 0.1415) and 0.02 (T 0.2802): 0.42 of the way, so 0.21 spacing ahead
printf '%s\n' "$out" | grep -q '^ 0.2  *0.21 ' && ok "a front moved is measured in spacings" ||
  fail "expected 0.21 spacings at T = 0.2: $out"

# rows: a 3-D run's two rows across the width, their fronts at 0.06 and 0.04 m (particles to
# x = 0.055 and 0.035), against a 2-D front of 0.05 m: +1 and -1 spacing
"$python" - "$tmp" <<'EOF2'
import os, sys
tmp = sys.argv[1]
r3, r2 = os.path.join(tmp, "run3d"), os.path.join(tmp, "run2d")
os.makedirs(os.path.join(r3, "snapshots"))
os.makedirs(r2)
with open(os.path.join(r3, "resolved_scene.json"), "w") as f:
    f.write('{"dimension": 3, "particle_spacing": 0.01}\n')
with open(os.path.join(r3, "front.csv"), "w") as f:
    f.write("t,T,front\n0,0,0.06\n0.01,0.1,0.06\n")
with open(os.path.join(r2, "front.csv"), "w") as f:
    f.write("t,T,front\n0,0,0.05\n0.02,0.2,0.05\n")
for k in (0, 1):
    with open(os.path.join(r3, "snapshots", f"snapshot_{k:06d}.csv"), "w") as f:
        f.write("id,phase,x,y,z,vx,vy,vz,pressure,number_density,kind,viscosity\n")
        n = 0
        for y, last in ((0.005, 6), (0.015, 4)):
            for i in range(last):
                f.write(f"{n},water,{(i + 0.5) * 0.01},{y},0.005,0,0,0,0,0,0,0\n")
                n += 1
        f.write(f"{n},wall0,-0.005,0.005,0.005,0,0,0,0,0,1,0\n")  # a ghost: not a row
EOF2
out="$("$python" "$script" rows "$tmp/run3d" "$tmp/run2d")"
printf '%s\n' "$out" | grep -Eq '^ *0.14 +2 +1.00 +1.00 +-1.00$' && ok "rows: foremost, median and rearmost row fronts" ||
  fail "expected a row '0.14 2 1.00 1.00 -1.00': $out"

rm "$tmp/case/RunPARTs.csv"
if err="$("$python" "$script" dsph "$tmp/case" --dp 0.01 -o "$tmp/x.csv" 2>&1)"; then
  fail "a case without RunPARTs.csv was accepted"
else
  printf '%s\n' "$err" | grep -q 'RunPARTs.csv' && ok "a missing part list is named" || fail "unexpected error: $err"
fi
rm "$tmp/run/profiles/index.csv"
if err="$("$python" "$script" wcmps "$tmp/run" -o "$tmp/x.csv" 2>&1)"; then
  fail "a run without profiles/index.csv was accepted"
else
  printf '%s\n' "$err" | grep -q 'index.csv' && ok "a missing profile index is named" || fail "unexpected error: $err"
fi

[ "$failures" -eq 0 ] || { echo "$failures failure(s)"; exit 1; }
echo "all peer_dam_break.py checks passed"
