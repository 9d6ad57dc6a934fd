#!/usr/bin/env bash
# The run stage against hostile ground (docs/robustness.md): each reproduction of the review that
# found the faults, run with the driver given, one table row each with its outcome: the exit code
# (or the signal, or "hang" when it was killed after LIMIT seconds), "internal error" when it said
# so, and what it changed that it must not (a file outside OUT, OUT itself on a refusal, a victim
# file behind a link). Run it with two drivers to compare builds:
#   scripts/hostile_run_table.sh build/bin/wcmps                 (this tree)
#   scripts/hostile_run_table.sh /path/to/old/build/bin/wcmps    (another build)
# Needs python3 (scripts/checkpoint_sections.py), c++ (a plugin that aborts), about 2 minutes.
# LIMIT (default 20) is the seconds after which a command counts as a hang.
set -uo pipefail
W_EXE="$(cd "$(dirname "$1")" && pwd)/$(basename "$1")"
root="$(cd "$(dirname "$0")/.." && pwd)"
limit="${LIMIT:-20}"
C="$root/configs"
T="$root/tests/data/scenes"
edit="python3 $root/scripts/checkpoint_sections.py"
work="$(mktemp -d)"
trap 'chmod -R u+w "$work" 2>/dev/null; rm -rf "$work"' EXIT
cd "$work" || exit 1
export OMP_NUM_THREADS=1

# attempt LABEL CMD...: runs CMD under the limit, sets rc, err, secs; prints nothing.
attempt() {
  label="$1"
  shift
  local start=$SECONDS
  timeout -s KILL "$limit" "$@" > "$work/out.txt" 2> "$work/err.txt"
  rc=$?
  secs=$((SECONDS - start))
  err="$(head -c 300 "$work/err.txt" | tr '\n' ' ')"
}
# outcome [EXTRA]: the row for the last attempt.
outcome() {
  local o
  if [ "$rc" -eq 137 ] && [ "$secs" -ge "$limit" ]; then
    o="hang (killed after ${limit} s)"
  elif [ "$rc" -gt 128 ]; then
    o="signal $(kill -l $((rc - 128)) 2>/dev/null || echo $((rc - 128)))"
  else
    o="exit $rc"
  fi
  grep -q "internal error" "$work/err.txt" && o="$o, internal error"
  [ -n "${1:-}" ] && o="$o, $1"
  printf '| %s | %s | %s |\n' "$label" "$o" "$(echo "$err" | cut -c1-140 | sed 's/|/\\|/g')"
}
manifest() { (cd "$1" && find . -printf '%p %y %s %T@\n' | sort | md5sum); }
base_run() {  # OUT STEPS: the tiny collapse with a checkpoint at the end
  "$W_EXE" run "$T/tiny_collapse.json" -o "$1" --quiet --max-steps "$2" --set output.checkpoint.at_end=true \
    --set output.interval=0.0005 --set 'output.formats=["vtu","csv"]' > /dev/null 2>&1
}

echo "driver: $W_EXE ($("$W_EXE" --version 2>&1 | head -n 1))"
echo
echo "| reproduction | outcome | stderr (start) |"
echo "|---|---|---|"

# 1. Output intervals that vanish next to t.
for s in output.interval=1e-14 output.interval=1e-12 output.checkpoint.interval=1e-30 output.checkpoint.interval=5e-324; do
  attempt "1. --set $s, 3 steps" "$W_EXE" run "$C/hydrostatic.json" -o "i_$RANDOM" --max-steps 3 --quiet --set "$s"
  outcome "${secs} s"
done

# 2. Hooks twice.
for h in '{"model":"particle_collision"}' '{"model":"particle_shifting"}' '{"model":"artificial_viscosity","alpha":0.1}'; do
  attempt "2. hooks [$h, the same]" "$W_EXE" run "$C/hydrostatic.json" -o "h_$RANDOM" --max-steps 3 --quiet --set "hooks=[$h,$h]"
  outcome
done
attempt "2. coulomb_wall_friction in hooks beside a wall with friction" "$W_EXE" run "$T/tiny_collapse.json" -o "h_c" \
  --max-steps 3 --quiet --set boundaries[0].friction=0.375 --set 'hooks=[{"model":"coulomb_wall_friction"}]'
outcome

# 3. The checkpoint as input.
base_run base 6
cp="base/checkpoints/checkpoint_000006.wcp"
cp -r base b3 && $edit "$cp" --patch field:phase 0 ffffffff -o b3/phase.wcp
attempt "3. field:phase of one particle 0xffffffff, valid checksum" "$W_EXE" run "$T/tiny_collapse.json" -o b3 --quiet \
  --max-steps 8 --set output.interval=0.0005 --set 'output.formats=["vtu","csv"]' --restart b3/phase.wcp
outcome
rm -rf b3a && cp -r base b3a
bytes="$($edit "$cp" --get field:phase | wc -c)"
$edit "$cp" --patch field:phase 0 "$(head -c "$bytes" /dev/zero | tr '\0' '\377' | od -An -v -tx1 | tr -d ' \n')" -o b3a/phase.wcp
attempt "3. every byte of field:phase 0xff, valid checksum" "$W_EXE" run "$T/tiny_collapse.json" -o b3a --quiet \
  --max-steps 8 --set output.interval=0.0005 --set 'output.formats=["vtu","csv"]' --restart b3a/phase.wcp
outcome
for name in "$work/escaped_abs.csv" "../escaped_rel.csv"; do
  rm -rf b3t && cp -r base b3t
  $edit "$cp" --get run | python3 -c "
import json, sys
r = json.load(sys.stdin)
r['output']['tables']['$name'] = r['output']['tables']['diagnostics.csv']
sys.stdout.write(json.dumps(r))" | $edit "$cp" --set run - -o b3t/table.wcp
  attempt "3. a table named $(basename "$name") (${name%%/*}...), valid checksum" "$W_EXE" run "$T/tiny_collapse.json" -o b3t \
    --quiet --max-steps 8 --set output.interval=0.0005 --set 'output.formats=["vtu","csv"]' --restart b3t/table.wcp
  written=""
  [ -e "$work/escaped_abs.csv" ] || [ -e "$work/escaped_rel.csv" ] && written="wrote outside OUT"
  outcome "$written"
  rm -f "$work/escaped_abs.csv" "$work/escaped_rel.csv"
done
rm -rf b3h && cp -r base b3h
truncate -s 20G b3h/checkpoints/checkpoint_000007.wcp && printf 'WCMPSCKP' | dd of=b3h/checkpoints/checkpoint_000007.wcp conv=notrunc 2> /dev/null
attempt "3. a 20 GB sparse checkpoint as PATH" "$W_EXE" run "$T/tiny_collapse.json" -o b3h --quiet --max-steps 8 \
  --set output.interval=0.0005 --set 'output.formats=["vtu","csv"]' --restart b3h/checkpoints/checkpoint_000007.wcp
outcome "${secs} s"
attempt "3. the same as the newest, --restart latest (an older good one beside it)" "$W_EXE" run "$T/tiny_collapse.json" \
  -o b3h --quiet --max-steps 8 --set output.interval=0.0005 --set 'output.formats=["vtu","csv"]' --restart latest
outcome "${secs} s"

# 4. A refused restart changes OUT.
rm -rf b4 && cp -r base b4
changed=0
tried=0
for args in "--restart b4/nothing.wcp" "--restart $work --set output.interval=0.0005" \
  "--restart latest --set phases[0].rheology.eta_0=2" "--restart latest --set particle_spacing=0.006" \
  "--restart latest --set output.formats=[\"csv\"]" "--restart latest --set dimension=3"; do
  before="$(manifest b4)"
  # shellcheck disable=SC2086
  "$W_EXE" run "$T/tiny_collapse.json" -o b4 --quiet --max-steps 8 --set output.interval=0.0005 \
    --set 'output.formats=["vtu","csv"]' $args > /dev/null 2>&1
  r=$?
  tried=$((tried + 1))
  [ "$r" -ne 0 ] && [ "$(manifest b4)" != "$before" ] && changed=$((changed + 1))
done
rc=0 secs=0 err=""
label="4. six refused restarts (a missing file, a folder, another scene x4)"
: > "$work/err.txt"
printf '| %s | %s | |\n' "$label" "$changed of $tried refused restarts changed OUT"
mkdir -p empty4
attempt "4. a checkpoint of another folder restarted into an empty folder" "$W_EXE" run "$T/tiny_collapse.json" -o empty4 \
  --quiet --max-steps 8 --set output.interval=0.0005 --set 'output.formats=["vtu","csv"]' --restart "$cp"
outcome "$(ls empty4 | wc -l) entries left in it"

# 5. Links inside OUT.
rm -rf b5 && cp -r base b5 && echo "the victim" > victim.txt && rm b5/log.txt && ln -s ../victim.txt b5/log.txt
attempt "5. --overwrite with OUT/log.txt -> ../victim.txt" "$W_EXE" run "$T/tiny_collapse.json" -o b5 --quiet \
  --max-steps 2 --overwrite
outcome "$( [ "$(cat victim.txt)" = "the victim" ] && echo "victim intact" || echo "victim overwritten")"
rm -rf b5p && cp -r base b5p && mkdir -p elsewhere && rm -rf b5p/snapshots && ln -s ../elsewhere b5p/snapshots
attempt "5. --overwrite with OUT/snapshots -> ../elsewhere" "$W_EXE" run "$T/tiny_collapse.json" -o b5p --quiet \
  --max-steps 2 --overwrite
outcome "$(ls elsewhere | wc -l) files in the link's target"

# 6. Two runs on one OUT.
rm -rf b6 && cp -r base b6
"$W_EXE" run "$T/tiny_collapse.json" -o b6 --quiet --max-steps 100000000 --set output.interval=0.0005 \
  --set 'output.formats=["vtu","csv"]' --set time.t_end=1000 --restart latest > /dev/null 2>&1 &
first=$!
sleep 2
attempt "6. run --overwrite while a run writes OUT" "$W_EXE" run "$T/tiny_collapse.json" -o b6 --quiet --max-steps 2 --overwrite
outcome
attempt "6. run --restart latest while a run writes OUT" "$W_EXE" run "$T/tiny_collapse.json" -o b6 --quiet --max-steps 2 \
  --set output.interval=0.0005 --set 'output.formats=["vtu","csv"]' --restart latest
outcome
kill -TERM "$first" 2> /dev/null
wait "$first" 2> /dev/null

# 7. A plugin folder with a library that aborts when opened, and no manifest.
mkdir -p boom
printf '#include <cstdlib>\n__attribute__((constructor)) static void boom() { std::abort(); }\n' > boom/boom.cpp
c++ -shared -fPIC boom/boom.cpp -o boom/libboom.so
attempt "7. check, WCMPS_PLUGIN_PATH=boom (built-in models only)" env WCMPS_PLUGIN_PATH="$work/boom" "$W_EXE" check "$C/hydrostatic.json"
outcome
attempt "7. run 2 steps, plugin_paths [boom]" "$W_EXE" run "$C/hydrostatic.json" -o b7 --quiet --max-steps 2 \
  --set "plugin_paths=[\"$work/boom\"]"
outcome
attempt "7. wcmps plugins, WCMPS_PLUGIN_PATH=boom" env WCMPS_PLUGIN_PATH="$work/boom" "$W_EXE" plugins
outcome "$(grep -q libboom "$work/err.txt" && echo "names libboom.so" || echo "names no file")"

# 8. Resource limits.
attempt "8. ulimit -f 100, the dam break" bash -c "ulimit -f 100; exec $W_EXE run $C/dam_break.json -o b8 --max-steps 3 --quiet"
outcome "$(find b8 -name '*.tmp.*' | wc -l) .tmp left, log: $(grep -c 'too large' b8/log.txt 2> /dev/null || echo 0) lines on it"
rm -rf b8k && cp -r base b8k && echo half > b8k/snapshots/snapshot_000009.csv.tmp.4242.0
attempt "8. restart after a SIGKILL left snapshots/...csv.tmp.4242.0" "$W_EXE" run "$T/tiny_collapse.json" -o b8k --quiet \
  --max-steps 8 --set output.interval=0.0005 --set 'output.formats=["vtu","csv"]' --restart latest
outcome "$(find b8k -name '*.tmp.*' | wc -l) .tmp left"

# 9. Nonsense.
attempt "9. grain_density 500 under water (S1)" "$W_EXE" check "$C/submerged_collapse_s1.json" --set phases[1].grain_density=500
outcome
attempt "9. a gate path down through the floor (S1)" "$W_EXE" check "$C/submerged_collapse_s1.json" \
  --set 'boundaries[1].path=[[0, 0, 0], [0.12, 0, -0.12]]'
outcome
attempt "9. the same face twice in friction_faces (S1)" "$W_EXE" check "$C/submerged_collapse_s1.json" \
  --set 'boundaries[0].friction_faces=["+x", "-x", "+x"]'
outcome

# 10. Messages.
attempt "10. --threads 99999999999" "$W_EXE" run "$C/hydrostatic.json" -o b10 --threads 99999999999
outcome
printf '{"scene": "%s", "vary": {"time.cfl": [0.1]}}' "$T/tiny_collapse.json" > sweep.json
attempt "10. sweep --jobs 99999999999999999999" "$W_EXE" sweep sweep.json -o b10s --jobs 99999999999999999999
outcome
printf '{"scene": "%s", "vary": {"time.cfl": [0.1]}}' "$work" > sweep_dir.json
attempt "10. a sweep whose scene is a folder" "$W_EXE" sweep sweep_dir.json --check
outcome
printf '{"scene": "/dev/zero", "vary": {"time.cfl": [0.1]}}' > sweep_zero.json
attempt "10. a sweep whose scene is /dev/zero" "$W_EXE" sweep sweep_zero.json --check
outcome
attempt "10. WCMPS_PLUGIN_PATH=/etc/hostname" env WCMPS_PLUGIN_PATH=/etc/hostname "$W_EXE" check "$C/hydrostatic.json"
outcome

# Anything left outside the folders above, in the work folder: nothing should be.
echo
echo "files outside the OUTs in the work folder: $(find "$work" -maxdepth 1 -name 'escaped*' | wc -l)"
