#!/usr/bin/env bash
# Where the implicit viscous solve starts: D1 (configs/dry_collapse_d1.json) run to its end with
# numerics.implicit.initial_guess = extrapolated and = last_velocity, at the tolerances given, on
# one thread (--fixed-threads), one run after the other. Prints per run the wall seconds, the steps,
# the CG iterations per solve (weighted by the steps of each output interval of diagnostics.csv),
# the predictor's share of the step (the implicit solve and its assembly, from the log) and the
# deposit (runout, H / h0, front stop). A benchmark: it prints figures and asserts nothing
# (docs/benchmarks.md, "The implicit solve's warm start"). Parsing needs only /usr/bin/python3.
# Usage: bench/implicit_start.sh [BUILD] [TOLERANCES, comma-separated] [-- extra arguments of wcmps run]
#   e.g. bench/implicit_start.sh build 1e-8,1e-10 -- --set particle_spacing=0.001725
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
tolerances=${2:-1e-8}
shift $(( $# < 2 ? $# : 2 ))
[ "${1:-}" = "--" ] && shift
extra=("$@")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

printf '| initial guess | tolerance | wall [s] | steps | CG iterations per solve | predictor share | runout | H / h0 | T_front_stop |\n'
printf '|---|---:|---:|---:|---:|---:|---:|---:|---:|\n'
IFS=, read -r -a tols <<< "$tolerances"
for tol in "${tols[@]}"; do
  for guess in extrapolated last_velocity; do
    rm -rf "$work/out"
    /usr/bin/time -f '%e' -o "$work/time" "$build/bin/wcmps" run configs/dry_collapse_d1.json -o "$work/out" \
      --quiet --threads 1 --fixed-threads --set "numerics.implicit.tolerance=$tol" \
      --set "numerics.implicit.initial_guess=$guess" "${extra[@]}" > /dev/null
    /usr/bin/python3 - "$work/out" "$(cat "$work/time")" "$guess" "$tol" << 'EOF'
import csv, json, re, sys
out, wall, guess, tol = sys.argv[1:5]
rows = list(csv.DictReader(open(f"{out}/diagnostics.csv")))
steps = weighted = 0.0
for before, row in zip(rows, rows[1:]):
    n = int(row["step"]) - int(before["step"])
    steps += n
    weighted += n * float(row["cg_iterations_per_solve"])
log = open(f"{out}/log.txt").read()
share = re.search(r"predictor ([0-9.]+)%", log).group(1)
dep = next(csv.DictReader(open(f"{out}/deposit.csv")))
h0 = json.load(open(f"{out}/resolved_scene.json"))["output"]["front"]["h0"]
print(f"| {guess} | {tol} | {float(wall):.1f} | {int(rows[-1]['step'])} | {weighted / max(steps, 1):.1f} | {share} % "
      f"| {float(dep['runout']):.4f} | {float(dep['H']) / h0:.4f} | {float(dep['T_front_stop']):.2f} |")
EOF
  done
done
