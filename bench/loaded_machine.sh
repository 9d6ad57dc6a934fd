#!/usr/bin/env bash
# One thread against two on a quiet and on a loaded machine: D1 (configs/dry_collapse_d1.json) at
# d_p = 1.5 d_g, the resolution of `make run`, for STEPS steps, run with --threads 1 and 2 in
# turn, first with nothing else running, then beside LOAD busy processes (`yes > /dev/null`; four
# is two per core on a 2-core machine). Prints per run the wall and CPU seconds and the
# context switches, and per condition the ratio 2 threads / 1 thread (pairs in turn, the median).
# A benchmark: it prints figures and asserts nothing (docs/benchmarks.md, "A loaded machine").
# Usage: bench/loaded_machine.sh [BUILD] [STEPS] [LOAD] [PAIRS] [-- extra arguments of wcmps run]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
steps=${2:-300}
load=${3:-4}
pairs=${4:-3}
shift $(( $# < 4 ? $# : 4 ))
[ "${1:-}" = "--" ] && shift
extra=("$@")
work=$(mktemp -d)
busy=()
stop_load() { for p in "${busy[@]}"; do kill "$p" 2> /dev/null || true; done; busy=(); }
trap 'stop_load; rm -rf "$work"' EXIT

run_once() {  # threads -> "wall cpu voluntary involuntary"
  local t=$1
  rm -rf "$work/out"
  /usr/bin/time -f '%e %U %S %w %c' -o "$work/time" "$build/bin/wcmps" run configs/dry_collapse_d1.json \
    -o "$work/out" --quiet --threads "$t" --max-steps "$steps" --set particle_spacing=0.001725 \
    --set output.interval=10 "${extra[@]}" > /dev/null
  awk '{printf "%.2f %.2f %d %d", $1, $2 + $3, $4, $5}' "$work/time"
}

printf '| load | pair | threads | wall [s] | CPU [s] | cores used | voluntary / involuntary switches |\n'
printf '|---|---:|---:|---:|---:|---:|---|\n'
for condition in quiet loaded; do
  if [ "$condition" = loaded ]; then
    for _ in $(seq "$load"); do yes > /dev/null & busy+=($!); done
    sleep 1
  fi
  ratios=()
  for pair in $(seq "$pairs"); do
    declare -A wall=()
    for t in 1 2; do
      read -r w c vol inv <<< "$(run_once "$t")"
      wall[$t]=$w
      label=$condition
      [ "$condition" = loaded ] && label="$load busy"
      printf '| %s | %d | %d | %s | %s | %.2f | %s / %s |\n' "$label" "$pair" "$t" "$w" "$c" \
        "$(echo "$c / $w" | bc -l)" "$vol" "$inv"
    done
    ratios+=("$(echo "${wall[2]} / ${wall[1]}" | bc -l)")
  done
  median=$(printf '%s\n' "${ratios[@]}" | sort -g | awk '{a[NR]=$1} END {print a[int((NR + 1) / 2)]}')
  echo "$condition: wall with 2 threads / wall with 1 thread, median of $pairs pairs: $(printf '%.2f' "$median")" \
    "(each: $(printf '%.2f ' "${ratios[@]}"))" >&2
  stop_load
done
