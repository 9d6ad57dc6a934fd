#!/usr/bin/env bash
# The paper's viscoplastic Poiseuille validation (Sec. 4.1; docs/reference_data.md section 1) for its three
# yield stresses tau_y = 1.0, 0.6, 0.0: runs configs/poiseuille_bingham.json for each to t = 2 and
# prints a markdown table of the RMSE of u/u0 against the analytic profile, the plug half-width
# (from the yielded flags) against y0 = tau_y / f_p, steps and wall time. Each run's folder keeps
# profile.csv and profile_summary.json.
#
# Usage: scripts/poiseuille_bingham.sh [OPTIONS] [-- EXTRA wcmps run ARGUMENTS]
#   -b BUILD     build folder (default: build)
#   -o OUT       folder for the three runs (default: runs/poiseuille_bingham); replaced
#   -s SPACING   particle spacing d_p (default: the config's 0.0125, the paper's)
#   -t THREADS   OpenMP threads (default: 2)
#   -y "LIST"    yield stresses to run (default: "1.0 0.6 0.0")
# Example, the explicit scheme as the paper ran it at the coarse resolution:
#   scripts/poiseuille_bingham.sh -s 0.025 -y 0.6 -o runs/pb_explicit -- --set numerics.viscous_integration=explicit
set -euo pipefail
cd "$(dirname "$0")/.."
build=build out=runs/poiseuille_bingham spacing="" threads=2 yields="1.0 0.6 0.0"
while getopts "b:o:s:t:y:" opt; do
  case $opt in
    b) build=$OPTARG ;; o) out=$OPTARG ;; s) spacing=$OPTARG ;; t) threads=$OPTARG ;; y) yields=$OPTARG ;;
    *) sed -n '2,17p' "$0"; exit 2 ;;
  esac
done
shift $((OPTIND - 1))
[ "${1:-}" = "--" ] && shift
extra=("$@")
mkdir -p "$out"
sets=()
[ -n "$spacing" ] && sets+=(--set "particle_spacing=$spacing")
printf '| tau_y | y0 | plug half-width | RMSE u/u0 | paper RMSE | steps | wall [s] |\n|---:|---:|---:|---:|---:|---:|---:|\n'
for tau in $yields; do
  case $tau in 1.0|1) paper=0.008 ;; 0.6) paper=0.005 ;; 0.0|0) paper=0.007 ;; *) paper=- ;; esac
  run="$out/tau_$tau"
  start=$(date +%s%N)
  "$build/bin/wcmps" run configs/poiseuille_bingham.json -o "$run" --overwrite --quiet --threads "$threads" \
    --set "phases[0].rheology.cohesion=$tau" --set "output.profile.reference.yield_stress=$tau" \
    ${sets[@]+"${sets[@]}"} ${extra[@]+"${extra[@]}"}
  end=$(date +%s%N)
  steps=$(tail -n 1 "$run/diagnostics.csv" | cut -d, -f2)
  ms=$(( (end - start) / 1000000 ))
  python3 - "$run/profile_summary.json" "$tau" "$paper" "$steps" "$ms" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
tau, paper, steps, ms = sys.argv[2], sys.argv[3], sys.argv[4], int(sys.argv[5])
plug = s.get("plug_half_width")
print(f"| {tau} | {s['y0']:.4f} | {plug:.4f} | {s['rmse_u_over_u0']:.4f} | {paper} | {steps} | {ms / 1000:.1f} |"
      if plug is not None else
      f"| {tau} | {s['y0']:.4f} | - | {s['rmse_u_over_u0']:.4f} | {paper} | {steps} | {ms / 1000:.1f} |")
PY
done
