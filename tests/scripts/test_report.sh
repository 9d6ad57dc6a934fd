#!/usr/bin/env bash
# Tests scripts/report.py (the validation report of a collapse run) on the synthetic run folder
# scripts/report_fixtures/d1_synthetic/ (not a simulation; see its README.txt), and on broken
# copies of it made in a temporary folder:
#   - the full fixture: exit 0, the four PNGs are non-empty PNG files, report.md holds the table
#     (header and every D1 row), the embedded figures, the guessed setup D1, and the fixture's verdicts;
#   - no deposit.csv, an empty t_stop, a single profile, no resolved_scene.json, S1 with and without
#     --dry-stop-T, a last profile made for the deposit-shape row: exit 0 with the matching words in
#     report.md;
#   - a missing OUT, a missing front.csv, a malformed front.csv/deposit.csv/profile, malformed
#     JSON: non-zero exit and a message naming the file.
# Usage: tests/scripts/test_report.sh          (PYTHON=... to use another interpreter)
# Exit 0: all passed; 1: a check failed; 77: /usr/bin/python3 has no matplotlib (skipped; install
# python3-matplotlib, e.g. scripts/install_deps.sh).
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
python="${PYTHON:-/usr/bin/python3}"
report="$root/scripts/report.py"
fixture="$root/scripts/report_fixtures/d1_synthetic"

if ! "$python" -c "import matplotlib" 2>/dev/null; then
  echo "SKIP: $python cannot import matplotlib (apt-get install -y python3-matplotlib)"
  exit 77
fi

tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
ok() { echo "ok: $*"; }

# expect_ok NAME OUT ARGS...: the report must succeed, into $tmp/NAME.report
expect_ok() {
  local name=$1 out=$2; shift 2
  if "$python" "$report" "$out" -o "$tmp/$name.report" "$@" >"$tmp/$name.log" 2>&1; then
    ok "$name: exit 0"
  else
    fail "$name: exit $? (expected 0): $(cat "$tmp/$name.log")"
  fi
}
# expect_fail NAME OUT PATTERN: non-zero exit with PATTERN (the file's name) in the message
expect_fail() {
  local name=$1 out=$2 pattern=$3 rc=0
  "$python" "$report" "$out" -o "$tmp/$name.report" >"$tmp/$name.log" 2>&1 || rc=$?
  if [ "$rc" -eq 0 ]; then
    fail "$name: exit 0 (expected non-zero)"
  elif ! grep -qF -- "$pattern" "$tmp/$name.log"; then
    fail "$name: exit $rc, but the message does not name '$pattern': $(cat "$tmp/$name.log")"
  else
    ok "$name: exit $rc, message: $(head -n1 "$tmp/$name.log")"
  fi
}
# has NAME TEXT: report.md of run NAME contains TEXT (fixed string)
has() {
  if grep -qF -- "$2" "$tmp/$1.report/report.md"; then ok "$1: report.md has '$2'"; else fail "$1: report.md lacks '$2'"; fi
}
png_ok() {
  local f=$1
  if [ -s "$f" ] && [ "$(head -c 4 "$f" | tail -c 3)" = "PNG" ]; then ok "$(basename "$f") is a non-empty PNG"
  else fail "$f: missing, empty or not a PNG"; fi
}
variant() { rm -rf "$tmp/$1"; cp -r "$fixture" "$tmp/$1"; echo "$tmp/$1"; }

# 1. The whole fixture (the setup is guessed from run.scene = configs/dry_collapse_d1.json).
expect_ok full "$fixture"
for f in surface_profiles.png runout.png height.png kinetic_energy.png; do png_ok "$tmp/full.report/$f"; done
has full "| quantity | reference | source | measured | comparison | verdict |"
has full "setup: D1 (guessed from the scene file name)"
has full "| final runout (L - l0)/l0, band of the laws | 0.598 to 1.08 (L_inf = 0.163 to 0.212 m) |"
for law in "Lube et al. 2005" "Lajeunesse et al. 2005 (1.8 a" "Lajeunesse et al. 2005 (about a)" "DEM, plane strain" "MPM, plane strain"; do
  has full "| final runout vs $law"
done
has full "| final height H/h0 (truncated deposit) |"
for st in "T_front_stop (front within one spacing of its final place)" "T_stop (kinetic energy below 0.01 of its peak)"; do
  has full "| stop time $st [tau_c] vs Lajeunesse | 2.5 to 3 |"
  has full "| stop time $st [tau_c] vs acceptance | 2 to 4 |"
done
has full "| deposit area / initial area | 0.9 to 1.1 |"
# The fixture's deposit (L = 0.185 m, H = 0.99 h0, T_stop = 2.8, T_front_stop = 2.6, area ratio 1.02)
# passes these rows.
if grep -E '^\| (final runout \(L - l0\)/l0, band|final height|stop time|deposit area)' "$tmp/full.report/report.md" \
    | grep -q -v '| pass |$'; then fail "full: a band row of the synthetic D1 deposit is not 'pass'"
else ok "full: the band rows of the synthetic D1 deposit pass"; fi
for f in surface_profiles.png runout.png height.png kinetic_energy.png; do has full "]($f)"; done
[ ! -e "$fixture/report" ] && ok "nothing written into the fixture" || fail "a report folder appeared in the fixture"

# 2. Robustness: what a run that stopped early or oddly leaves.
d=$(variant nodep); rm "$d/deposit.csv"; head -n 25 "$fixture/front.csv" >"$d/front.csv"
expect_ok nodep "$d"; has nodep "No deposit.csv"; has nodep "(provisional)"; has nodep "n/a (no deposit.csv)"
png_ok "$tmp/nodep.report/runout.png"

d=$(variant nostop); sed -i '2s/^\([^,]*\),[^,]*,[^,]*,[^,]*,[^,]*,/\1,,,,,/' "$d/deposit.csv"
expect_ok nostop "$d"; has nostop "never stopped (nan in deposit.csv"
if grep -F "| stop time" "$tmp/nostop.report/report.md" | grep -q "from deposit.csv"; then
  fail "nostop: a stop time is still read from the emptied deposit.csv"; else ok "nostop: no stop time left"; fi

# Without deposit.csv both stop times come from front.csv: the fixture's front stops at T = 2.6.
d=$(variant nodepfull); rm "$d/deposit.csv"; expect_ok nodepfull "$d"
has nodepfull "| stop time T_front_stop (front within one spacing of its final place) [tau_c] vs acceptance | 2 to 4 | acceptance band | 2.6 (from front.csv"

# A deposit.csv written before the front's stop was added: computed from front.csv, with a note.
d=$(variant olddep); cut -d, -f1-3,6- "$fixture/deposit.csv" >"$d/deposit.csv"
expect_ok olddep "$d"; has olddep "deposit.csv has no front stop time"
has olddep "| stop time T_front_stop (front within one spacing of its final place) [tau_c] vs acceptance | 2 to 4 | acceptance band | 2.6 (from front.csv) | inside | pass |"

d=$(variant single); printf 'file,t,T\nsurface_000012.csv,0.473131,6\n' >"$d/profiles/index.csv"
expect_ok single "$d"; has single "Only one surface profile"; png_ok "$tmp/single.report/surface_profiles.png"

d=$(variant noscene); rm "$d/resolved_scene.json"
expect_ok noscene "$d"; has noscene "resolved_scene.json\` is missing"; has noscene "generic report without references"

expect_ok s1 "$fixture" --setup S1; has s1 "not compared (no --dry-stop-T)"; has s1 "not compared (no --dry-front-stop-T)"
expect_ok s1dry "$fixture" --setup s1 --dry-stop-T 1.2 --dry-front-stop-T 1.0
has s1dry "| >= 2.4 (2 x 1.2) |"; has s1dry "| >= 2 (2 x 1) | docs/reference_data.md §4 (about 2.5 x); acceptance band | 2.6 (from deposit.csv) | 2.6 x dry | pass |"

# A submerged run that left no deposit.csv: its verdicts are provisional.
d=$(variant s1nodep); rm "$d/deposit.csv"
expect_ok s1nodep "$d" --setup S1 --dry-front-stop-T 1.0; has s1nodep "| pass (provisional) |"
# A dry stop time must be positive: exit 2 (bad command line), naming the option.
rc=0; "$python" "$report" "$fixture" --setup S1 --dry-front-stop-T 0 -o "$tmp/zero.report" >"$tmp/zero.log" 2>&1 || rc=$?
if [ "$rc" -eq 2 ] && grep -qF -- "--dry-front-stop-T" "$tmp/zero.log"; then ok "zero dry stop: exit 2 naming the option"
else fail "zero dry stop: exit $rc: $(cat "$tmp/zero.log")"; fi

# The deposit-shape row, on a last profile made for it: highest 0.061 m = h0 at x = 0.25 l0, within
# 5 % of it (>= 0.05795 m) out to x = 0.5 l0, 0.058 / 0.061 = 0.951 of it at the back wall.
d=$(variant shape); printf 'x,h\n0.0051,0.058\n0.0255,0.061\n0.051,0.059\n0.0765,0.04\n0.102,0.02\n' >"$d/profiles/surface_000012.csv"
expect_ok shape "$d"
has shape "| final deposit shape | truncated, flat top at h0 | docs/reference_data.md §3, §4 | top within 5% of its highest (1 h0, at x = 0.25 l0) out to x = 0.5 l0; h at the back wall 0.951 of the highest (last profile, T = 6) |"
expect_ok shapes2 "$d" --setup S2; has shapes2 "| final deposit shape | triangular, concave top, as dry |"
# With h_smooth (wcmps's smoothed surface) the shape is measured from it: the tooth of h at
# x = 0.75 l0 (0.060 m, a grain on the slope) would carry the flat top out to 0.75 l0.
d=$(variant smooth)
for f in "$d"/profiles/surface_*.csv; do awk -F, 'NR == 1 {print $0 ",h_smooth"; next} {print $0 "," $2}' "$f" >"$f.tmp"; mv "$f.tmp" "$f"; done
printf 'x,h,h_smooth\n0.0051,0.058,0.058\n0.0255,0.061,0.061\n0.051,0.059,0.059\n0.0765,0.060,0.04\n0.102,0.02,0.02\n' \
  >"$d/profiles/surface_000012.csv"
expect_ok smooth "$d"
has smooth "top within 5% of its highest (1 h0, at x = 0.25 l0) out to x = 0.5 l0"
if grep -qF "no h_smooth column" "$tmp/smooth.report/report.md"; then fail "smooth: notes a missing h_smooth"; else ok "smooth: reads h_smooth"; fi
has shape "no h_smooth column"

# The peak-grain-speed row: n/a without the phase's density; with it (rho_b = 1575), the fixture's
# largest kinetic energy from T = 1 on (1.20012 J/m at T = 1.4) over A0 = 0.006222 m^2 gives
# v = sqrt(2 x 1.20012 / (1575 x 0.006222)) = 0.4949 m/s, / sqrt(9.81 x 0.061) = 0.640.
has full "| peak grain speed sqrt(2 KE / (rho_b A0)) from T = 1, / sqrt(g h0) | — | docs/reference_data.md §4 | n/a (needs the phase density"
d=$(variant speed)
"$python" - "$d/resolved_scene.json" <<'PY'
import json, sys
path = sys.argv[1]
scene = json.load(open(path))
scene["phases"] = [{"name": scene["output"]["front"]["phase"], "kind": "granular", "density": 1575.0}]
json.dump(scene, open(path, "w"))
PY
expect_ok speed "$d"; has speed "| 0.64 (0.495 m/s at T = 1.4) |"

# 3. Errors: non-zero exit, message naming the file.
expect_fail missing "$tmp/no_such_run" "$tmp/no_such_run"
d=$(variant nofront); rm "$d/front.csv"; expect_fail nofront "$d" "$d/front.csv"
d=$(variant badnum); sed -i '5s/^\([^,]*,[^,]*\),[^,]*,/\1,abc,/' "$d/front.csv"; expect_fail badnum "$d" "front.csv:5"
d=$(variant badcols); sed -i '7s/,[^,]*$//' "$d/front.csv"; expect_fail badcols "$d" "front.csv:7"
d=$(variant badhead); printf 'x,y\n1,2\n' >"$d/front.csv"; expect_fail badhead "$d" "front.csv"
d=$(variant baddep); printf 't_end,L\n1,2\n' >"$d/deposit.csv"; expect_fail baddep "$d" "deposit.csv"
d=$(variant badprof); printf 'x,h\n1,2,3\n' >"$d/profiles/surface_000003.csv"; expect_fail badprof "$d" "surface_000003.csv"
d=$(variant badjson); echo '{"a":' >"$d/resolved_scene.json"; expect_fail badjson "$d" "resolved_scene.json"

if [ "$failures" -ne 0 ]; then echo "$failures check(s) failed"; exit 1; fi
echo "all report.py checks passed"
