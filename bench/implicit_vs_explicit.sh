#!/usr/bin/env bash
# Explicit against implicit viscosity on the high-viscosity Newtonian Poiseuille flow of
# configs/poiseuille_newtonian.json (eta = 10, rho = 1, f = 80) to t = 0.1 (steady within 1e-4):
# steps, wall time, RMSE of u/u0 against the analytic profile, CG iterations per step.
# A benchmark: it prints figures and asserts nothing. Usage: bench/implicit_vs_explicit.sh [BUILD] [THREADS]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
threads=${2:-2}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
printf '| integration | steps | wall [s] | RMSE u/u0 | CG iterations per step |\n|---|---:|---:|---:|---:|\n'
for mode in explicit implicit; do
  start=$(date +%s%N)
  "$build/bin/wcmps" run configs/poiseuille_newtonian.json -o "$work/$mode" --quiet --threads "$threads" \
    --set numerics.viscous_integration=$mode --set output.interval=0.1
  end=$(date +%s%N)
  last=$(tail -n 1 "$work/$mode/diagnostics.csv")
  steps=$(echo "$last" | cut -d, -f2)
  cg=$(echo "$last" | awk -F, '{print $(NF-2)}')
  snap=$(ls "$work/$mode"/snapshots/*.csv | tail -n 1)
  err=$(python3 scripts/poiseuille_error.py "$snap" --force 80 --viscosity 10 --half-width 0.5)
  ms=$(( (end - start) / 1000000 ))
  printf '| %s | %s | %d.%03d | %s | %s |\n' "$mode" "$steps" $((ms / 1000)) $((ms % 1000)) "$err" "$cg"
done
