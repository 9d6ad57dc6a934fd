#!/usr/bin/env bash
# Fingerprints of the shipped scenes: runs each configs/*.json for a fixed number of steps and
# prints one SHA-256 per scene over everything the run wrote that is not a wall-clock figure
# (the final CSV snapshot with every field, diagnostics.csv without its wall_seconds and
# collisions columns (a count of the DPC hook's corrections, present only when it runs; their
# effect is in the snapshot),
# front.csv, profiles/, deposit.csv, profile.csv). Two builds that print the same fingerprints
# computed the same bits; a refactoring that claims "results unchanged" shows it this way:
#
#   scripts/scene_fingerprints.sh build/bin/wcmps > after.txt
#   scripts/scene_fingerprints.sh /path/to/old/build/bin/wcmps > before.txt
#   diff before.txt after.txt
#
# Compare fingerprints taken with the same THREADS (default 2): the particle state is the same on
# any number of threads, but the energy sums of diagnostics.csv are OpenMP reductions whose last
# bits follow the thread count.
#
# Usage: scene_fingerprints.sh WCMPS_EXE [STEPS (default 400)] [SCENE.json ...]
# Extra --set arguments for every scene can be given in FINGERPRINT_SET (space-separated).
set -euo pipefail
exe=${1:?usage: scene_fingerprints.sh WCMPS_EXE [STEPS] [SCENE.json ...]}
steps=${2:-400}
shift $(( $# >= 2 ? 2 : 1 ))
root=$(cd "$(dirname "$0")/.." && pwd)
scenes=("$@")
[ ${#scenes[@]} -gt 0 ] || scenes=("$root"/configs/*.json)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
extra=()
for s in ${FINGERPRINT_SET:-}; do extra+=(--set "$s"); done
for scene in "${scenes[@]}"; do
  name=$(basename "$scene" .json)
  out="$work/$name"
  if ! "$exe" run "$scene" -o "$out" --quiet --threads "${THREADS:-2}" --max-steps "$steps" \
      --set 'output.formats=["csv"]' "${extra[@]}" > "$work/$name.log" 2>&1; then
    echo "$name FAILED (exit $?): $(tail -1 "$work/$name.log")"
    continue
  fi
  last=$(ls "$out"/snapshots/*.csv | sort | tail -1)
  {
    cat "$last"
    # diagnostics.csv without the wall-clock and collision-count columns
    awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) if ($i == "wall_seconds" || $i == "collisions") skip[i] = 1 }
             { line = ""; for (i = 1; i <= NF; ++i) if (!(i in skip)) line = line (line == "" ? "" : ",") $i; print line }' \
      "$out/diagnostics.csv"
    for f in front.csv deposit.csv profile.csv; do if [ -f "$out/$f" ]; then cat "$out/$f"; fi; done
    if [ -d "$out/profiles" ]; then cat "$out"/profiles/*.csv; fi
  } | sha256sum | awk -v n="$name" '{ print n, $1 }'
done
