#!/usr/bin/env bash
# What the corrected operators cost (docs/benchmarks.md, "The corrected operators"): the inclined
# mu(I) flow of configs/incline_mu_i.json (0.5 mm: 320 grains, 64 wall ghosts) for a fixed number of
# steps from rest, with the paper's operators and with each correction the scene may
# turn on (numerics.strain_rate, numerics.viscous_laplacian, numerics.pressure_gradient), the
# shifting hook at the shear's speed in every run. Prints each run's wall time and the driver's own
# particle-steps per second and its time per stage, and the wall time over the paper's run's.
# A benchmark: it prints figures and asserts nothing; compare only within one call.
# Usage: bench/operator_corrections.sh [BUILD] [THREADS] [STEPS]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
threads=${2:-1}
steps=${3:-10000}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
common=(--quiet --threads "$threads" --max-steps "$steps" --set time.t_end=100 --set output.interval=100)
paper=(--set numerics.strain_rate=paper --set numerics.viscous_laplacian=paper)
declare -A sets=(
  [paper]="${paper[*]}"
  [strain_rate]="--set numerics.strain_rate=corrected --set numerics.viscous_laplacian=paper"
  [strain_rate+laplacian]="--set numerics.strain_rate=corrected --set numerics.viscous_laplacian=corrected"
  [all_three]="--set numerics.strain_rate=corrected --set numerics.viscous_laplacian=corrected --set numerics.pressure_gradient=corrected"
)
printf '| operators corrected | wall [s] | / paper | particle-steps/s | time per stage |\n|---|---:|---:|---:|---|\n'
base=""
for name in paper strain_rate strain_rate+laplacian all_three; do
  read -r -a extra <<<"${sets[$name]}"
  start=$(date +%s%N)
  "$build/bin/wcmps" run configs/incline_mu_i.json -o "$work/$name" "${common[@]}" "${extra[@]}"
  end=$(date +%s%N)
  ms=$(((end - start) / 1000000))
  [ -z "$base" ] && base=$ms
  rate=$(grep -o '[0-9.e+]* particle-steps/s' "$work/$name/log.txt" | tail -n 1 | cut -d' ' -f1)
  stages=$(grep -o 'time per stage of the step: .*' "$work/$name/log.txt" | tail -n 1 | sed 's/time per stage of the step: //')
  printf '| %s | %d.%03d | %s | %s | %s |\n' "$name" $((ms / 1000)) $((ms % 1000)) \
    "$(awk -v a="$ms" -v b="$base" 'BEGIN { printf "%.2f", a / b }')" "$rate" "$stages"
done
