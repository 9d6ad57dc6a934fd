#!/bin/bash
# Two builds of wcmps on the same cases, whole-process wall time, in turn (A B A B ...) after one
# warm-up pair, so that a drift of the machine's speed falls on both: per case the median of each
# and the median of the pair-by-pair ratios A / B (min-max). docs/benchmarks.md, "The first
# performance pass as a whole".
#
# usage: bench/before_after.sh A_BUILD B_BUILD [PAIRS] [CASES...]
#   A_BUILD, B_BUILD  build trees (each with bin/wcmps and its plugins)
#   PAIRS             timed pairs per case (default 5)
#   CASES             dam1 dam2 d1_1 d1_2 (default: these): the 80k dam break for 100 steps and D1 at
#                     d_g for 300 steps, on 1 and 2 threads; dam3_1 dam3_2: the 3-D dam break
#                     (16,000 water, 73,536 wall particles) for 30 steps on 1 and 2 threads
# A run of A gets --fixed-threads when its build has the flag (builds before the thread governor
# do not); on one thread it changes nothing.
set -euo pipefail
[ $# -ge 2 ] || { sed -n '2,13p' "$0"; exit 2; }
A=$1/bin/wcmps B=$2/bin/wcmps PAIRS=${3:-5}
shift $(( $# >= 3 ? 3 : 2 ))
CASES=${*:-dam1 dam2 d1_1 d1_2}
ROOT=$(cd "$(dirname "$0")/.." && pwd)
OUT=$(mktemp -d)
trap 'rm -rf "$OUT"' EXIT
for exe in "$A" "$B"; do [ -x "$exe" ] || { echo "no $exe" >&2; exit 2; }; done

fixed() { "$1" run --help 2>&1 | grep -q -- --fixed-threads && echo --fixed-threads || true; }

args_of() {
  case $1 in
    dam1) echo "$ROOT/configs/dam_break.json --threads 1 --max-steps 100 --set particle_spacing=0.0005 --set output.interval=10" ;;
    dam2) echo "$ROOT/configs/dam_break.json --threads 2 --max-steps 100 --set particle_spacing=0.0005 --set output.interval=10" ;;
    d1_1) echo "$ROOT/configs/dry_collapse_d1.json --threads 1 --max-steps 300 --set output.interval=10" ;;
    d1_2) echo "$ROOT/configs/dry_collapse_d1.json --threads 2 --max-steps 300 --set output.interval=10" ;;
    dam3_1) echo "$ROOT/configs/dam_break_3d.json --threads 1 --max-steps 30 --set output.interval=10" ;;
    dam3_2) echo "$ROOT/configs/dam_break_3d.json --threads 2 --max-steps 30 --set output.interval=10" ;;
    *) echo "unknown case $1" >&2; exit 2 ;;
  esac
}

wall() {  # wall seconds of one run
  local exe=$1; shift
  /usr/bin/time -f %e -o "$OUT/t" "$exe" run "$@" -o "$OUT/run" --overwrite --quiet > /dev/null 2>&1
  cat "$OUT/t"
}

echo "A = $A ($("$A" --version | head -1)); B = $B ($("$B" --version | head -1)); $PAIRS pairs per case, $(nproc) CPUs, $(date -u +%FT%TZ)"
echo "| case | A median [s] | B median [s] | A / B median (min-max) |"
echo "|---|---:|---:|---:|"
FA=$(fixed "$A") FB=$(fixed "$B")
for c in $CASES; do
  read -r -a args <<< "$(args_of "$c")"
  wall "$A" "${args[@]}" $FA > /dev/null; wall "$B" "${args[@]}" $FB > /dev/null  # warm-up pair
  ta=() tb=()
  for _ in $(seq "$PAIRS"); do
    ta+=("$(wall "$A" "${args[@]}" $FA)")
    tb+=("$(wall "$B" "${args[@]}" $FB)")
  done
  python3 - "$c" "${ta[*]}" "${tb[*]}" <<'PY'
import statistics, sys
case, a, b = sys.argv[1], [float(x) for x in sys.argv[2].split()], [float(x) for x in sys.argv[3].split()]
r = [x / y for x, y in zip(a, b)]
print(f"| {case} | {statistics.median(a):.2f} | {statistics.median(b):.2f} | {statistics.median(r):.3f} ({min(r):.3f}-{max(r):.3f}) |")
PY
done
