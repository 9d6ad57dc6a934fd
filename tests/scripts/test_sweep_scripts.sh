#!/usr/bin/env bash
# Tests scripts/sweep_order.py and scripts/sweep_spread.py on a sweep.csv written here: four runs
# of a list sweep whose error is 3 d_p^2 (the order must come out +2.00), one more run at the same
# d_p (refused unless --runs leaves it out), and a failed run (left out); then the spread of three
# repeats of one setting (mean and range of runout and H in mm) beside a group of one.
# Usage: tests/scripts/test_sweep_scripts.sh   (PYTHON=... to use another interpreter)
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
python="${PYTHON:-python3}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
ok() { echo "ok: $*"; }

mkdir -p "$tmp/order"
cat > "$tmp/order/sweep.csv" <<'CSV'
name,knob,value,overrides,status,wall_seconds,rmse_u_over_u0
000_dp=0.1_plain,list,"particle_spacing=0.1",particle_spacing=0.1 time.t_end=2,done,1,0.03
001_dp=0.05_plain,list,"particle_spacing=0.05",particle_spacing=0.05 time.t_end=2,done,2,0.0075
002_dp=0.025_plain,list,"particle_spacing=0.025",particle_spacing=0.025 time.t_end=2,done,4,0.001875
003_dp=0.0125_plain,list,"particle_spacing=0.0125",particle_spacing=0.0125 time.t_end=2,failed,8,nan
004_dp=0.025_other,list,"particle_spacing=0.025, m=5",particle_spacing=0.025 m=5,done,4,0.5
CSV
if "$python" "$root/scripts/sweep_order.py" "$tmp/order" > "$tmp/o1" 2> "$tmp/e1"; then
  fail "two runs at d_p = 0.025 accepted: $(cat "$tmp/o1")"
else
  grep -q "both have particle_spacing = 0.025" "$tmp/e1" && ok "two runs at one d_p refused" \
    || fail "unexpected message: $(cat "$tmp/e1")"
fi
out="$("$python" "$root/scripts/sweep_order.py" "$tmp/order" --runs '_plain$')"
printf '%s\n' "$out" | grep -q "(least squares, 3 runs): +2.00" && ok "order +2.00 from the overrides of a list" \
  || fail "expected order +2.00 over 3 runs: $out"
printf '%s\n' "$out" | grep -q "slope from 0.025 to 0.05: +2.00" && ok "slope between neighbours" \
  || fail "expected a slope of +2.00: $out"

mkdir -p "$tmp/spread"
cat > "$tmp/spread/sweep.csv" <<'CSV'
name,status,wall_seconds,runout,H,surface_rmse_vs_finest
000_fast_a,done,10,0.8,0.058,0
001_fast_b,done,12,0.6,0.060,0.002
002_fast_c,done,14,0.7,0.059,0.001
003_slow_a,done,100,0.9,0.061,0.003
004_slow_b,failed,5,nan,nan,nan
CSV
out="$("$python" "$root/scripts/sweep_spread.py" "$tmp/spread")"
printf '%s\n' "$out" | grep -qF "| fast | 3 | 12.0 | 0.7 (0.6 to 0.8) | 59 (58 to 60) | 1 (0 to 2) |" \
  && ok "a group of three: mean and range, H and the RMSE in mm" || fail "unexpected table: $out"
printf '%s\n' "$out" | grep -qF "| slow | 1 | 100.0 |" && ok "the failed run left out of its group" \
  || fail "unexpected table: $out"
if "$python" "$root/scripts/sweep_spread.py" "$tmp/spread" --figures nonsense > /dev/null 2> "$tmp/e2"; then
  fail "an unknown figure accepted"
else
  grep -q "nonsense is not a column" "$tmp/e2" && ok "an unknown figure refused" || fail "$(cat "$tmp/e2")"
fi

[ "$failures" -eq 0 ] || { echo "$failures failure(s)"; exit 1; }
echo "all sweep script checks passed"
