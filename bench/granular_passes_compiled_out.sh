#!/usr/bin/env bash
# The Newtonian dam break with and without the granular passes compiled into the core: a scene
# that needs no granular pass must not pay for it.
#
# Builds (once) a second tree, build-nogranular/, with -DWCMPS_GRANULAR_PASSES=OFF (the strain
# rate, volume fraction and effective pressure calls compiled out of the step), then compares
# the dam break (configs/dam_break.json, 1 thread) run by both trees' drivers:
#   1. instructions executed inside Simulation::step over STEPS steps (valgrind --tool=callgrind,
#      collecting in step() only): nearly independent of what else the machine does (two runs of
#      one binary differ by a few thousandths of a percent);
#   2. wall time: wcmps_bench from both trees in turn, A B A B ..., PAIRS pairs, each pair's
#      particle-steps per second and their ratio, and the median ratio with its range (the pairs
#      keep a drift of the machine's speed from biasing the ratio; a shared machine's speed jumps
#      by tens of percent between runs, so read the median, not one pair).
# Usage: bench/granular_passes_compiled_out.sh [PAIRS (9)] [STEPS (30)]
# Needs valgrind (scripts/install_deps.sh does not install it: apt-get install valgrind) and any
# python3. It asserts nothing.
set -euo pipefail
cd "$(dirname "$0")/.."
pairs=${1:-9}
steps=${2:-30}
for tree in build build-nogranular; do
  opt=ON
  [ "$tree" = build-nogranular ] && opt=OFF
  if ! grep -q "WCMPS_GRANULAR_PASSES:BOOL=$opt" "$tree/CMakeCache.txt" 2>/dev/null; then
    cmake -S . -B "$tree" -DCMAKE_BUILD_TYPE=Release -DWCMPS_GRANULAR_PASSES=$opt -DWCMPS_BUILD_TESTS=OFF > /dev/null
  fi
  cmake --build "$tree" -j "$(nproc)" --target wcmps wcmps_bench wcmps_plugins > /dev/null
done
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

echo "### Instructions inside Simulation::step, dam break, $steps steps, 1 thread (callgrind)"
echo
echo "| build | instructions | per step |"
echo "|---|---:|---:|"
declare -A count
for tree in build build-nogranular; do
  valgrind --tool=callgrind --callgrind-out-file="$tmp/cg.$tree" "--toggle-collect=wcmps::Simulation<2>::step(double)" \
    "$tree/bin/wcmps" run configs/dam_break.json -o "$tmp/run.$tree" --max-steps "$steps" --quiet --threads 1 \
    --set 'output.formats=[]' > "$tmp/vg.$tree" 2>&1
  count[$tree]=$(grep -o "Collected : [0-9]*" "$tmp/vg.$tree" | grep -o "[0-9]*$")
  echo "| $tree | ${count[$tree]} | $(( count[$tree] / steps )) |"
done
python3 -c "a, b = ${count[build]}, ${count[build-nogranular]}; print(f'\nwith / compiled out: {a / b:.6f} ({a - b:+d} instructions over $steps steps)\n')"

echo "### Wall time, dam break at 20k particles, 1 thread (wcmps_bench, pairs in turn)"
echo
flags=(--sizes 20k --threads 1 --steps 100 --warmup 3 --no-output)
for ((k = 0; k < pairs; ++k)); do
  build/bin/wcmps_bench "${flags[@]}" --json "$tmp/with_$k.json" > /dev/null 2>&1
  build-nogranular/bin/wcmps_bench "${flags[@]}" --json "$tmp/without_$k.json" > /dev/null 2>&1
done
python3 - "$tmp" "$pairs" <<'PY'
import json, statistics, sys
tmp, pairs = sys.argv[1], int(sys.argv[2])
def rate(path):
    c = json.load(open(path))["cases"][0]
    return c["particle_steps_per_second"], c["phase_particles"] + c["wall_particles"]
ratios = []
print("| pair | with the granular passes [particle-steps/s] | compiled out [particle-steps/s] | with / without |")
print("|---:|---:|---:|---:|")
for k in range(pairs):
    (a, n), (b, _) = rate(f"{tmp}/with_{k}.json"), rate(f"{tmp}/without_{k}.json")
    ratios.append(a / b)
    print(f"| {k + 1} | {a:,.0f} | {b:,.0f} | {a / b:.3f} |")
print(f"\n{n} particles: median ratio {statistics.median(ratios):.3f} (range {min(ratios):.3f} to {max(ratios):.3f})"
      f" over {pairs} pairs")
PY
