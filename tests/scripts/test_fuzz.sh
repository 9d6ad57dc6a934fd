#!/usr/bin/env bash
# The libFuzzer targets of tests/fuzz/ for a short run over their seed corpora:
#   1. a separate tree, BUILD_DIR/build-fuzz (or a temporary folder), configured with clang++-14
#      and -DWCMPS_FUZZ=ON (ASan and UBSan over the whole tree), of which only the fuzz targets and
#      what they need are built: the core, the driver and the built-in plugins (the plugins' manifests
#      are written by the driver), fuzz_scene and fuzz_checkpoint;
#   2. each target run for FUZZ_SECONDS seconds (default 30, so 60 s in all) with
#      -max_len=65536 -timeout=10 -rss_limit_mb=2048; fuzz_scene over configs/*.json,
#      tests/data/scenes/*.json and the --set lines of tests/fuzz/seeds/scene, fuzz_checkpoint over a
#      small valid container and a real checkpoint of the tiny collapse, whole and as a body for the
#      framing pass (written by the fuzz tree's driver, whose run folder is the one the target's
#      restore pass checks against, -max_len 131072);
#      what either finds new is kept in BUILD_DIR/build-fuzz/fuzz-corpus/.
# Not part of `make test` (it builds a second tree): `make fuzz` runs it.
# Usage: tests/scripts/test_fuzz.sh [BUILD_DIR]
# Exit 0: no finding; 1: a finding (the reproducer's path printed, with the command that replays
# it) or a failed build; 77: no clang++-14, no libFuzzer or no OpenMP for clang (skipped).
# FUZZ_CXX names another clang++ (default clang++-14).
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
cxx="${FUZZ_CXX:-clang++-14}"
seconds="${FUZZ_SECONDS:-30}"
jobs="${FUZZ_JOBS:-2}"
skip() { echo "SKIP: $*"; exit 77; }
fail() { echo "FAIL: $*"; exit 1; }
[[ "$seconds" =~ ^[0-9]+$ ]] && [ "$seconds" -gt 0 ] || fail "FUZZ_SECONDS=$seconds is not a positive number of seconds"

probe="$(mktemp -d)"
work=""
trap 'rm -rf "$probe" ${work:+"$work"}' EXIT
command -v "$cxx" > /dev/null || skip "$cxx is not installed"
printf 'extern "C" int LLVMFuzzerTestOneInput(const unsigned char*, unsigned long) { return 0; }\n' > "$probe/fuzz.cpp"
"$cxx" -fsanitize=fuzzer,address,undefined "$probe/fuzz.cpp" -o "$probe/fuzz" > "$probe/fuzz.log" 2>&1 ||
  { cat "$probe/fuzz.log"; skip "$cxx cannot link a libFuzzer target (libclang-rt-14-dev)"; }
printf '#include <omp.h>\nint main() { return omp_get_max_threads() > 0 ? 0 : 1; }\n' > "$probe/omp.cpp"
{ "$cxx" -fopenmp "$probe/omp.cpp" -o "$probe/omp" && "$probe/omp"; } > "$probe/omp.log" 2>&1 ||
  { cat "$probe/omp.log"; skip "$cxx has no OpenMP runtime (libomp-14-dev)"; }

if [ $# -ge 1 ]; then
  mkdir -p "$1"
  build="$(cd "$1" && pwd)/build-fuzz"
else
  build="$(mktemp -d)/build-fuzz"  # kept: a finding's reproducer lives in it
fi
mkdir -p "$build"
log="$build/test_fuzz.log"
: > "$log"
start=$SECONDS

# -O1 with line tables: fast enough to fuzz, symbolized stack traces; no -DNDEBUG (asserts stay).
cmake -S "$root" -B "$build" -DCMAKE_CXX_COMPILER="$cxx" -DWCMPS_FUZZ=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" >> "$log" 2>&1 ||
  { tail -n 40 "$log"; fail "the fuzz tree does not configure ($log)"; }
cmake --build "$build" -j "$jobs" --target wcmps fuzz_scene fuzz_checkpoint >> "$log" 2>&1 ||
  { tail -n 60 "$log"; fail "the fuzz targets do not build ($log)"; }
echo "ok: fuzz_scene and fuzz_checkpoint built in $build ($((SECONDS - start)) s)"

# The checkpoint seeds: a valid container of one section, and the body of one (what pass (b) frames).
seeds="$build/fuzz-seeds/checkpoint"
mkdir -p "$seeds"
body='\x02\x00\x00\x00\x04\x00\x00\x00meta\x02\x00\x00\x00\x00\x00\x00\x00{}\x09\x00\x00\x00particles\x04\x00\x00\x00\x00\x00\x00\x00\x00\x00\x80\x3f'
printf "$body" > "$seeds/body.bin"
printf 'WCMPSCKP\x01\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00' > "$seeds/empty_bad_checksum.wcp"

# A real checkpoint: the tiny collapse, 4 steps, by the fuzz tree's driver; its run folder stays
# for the restore pass of fuzz_checkpoint (WCMPS_FUZZ_RESTART_OUT).
restart_run="$build/fuzz-seeds/restart_run"
rm -rf "$restart_run"
ASAN_OPTIONS=detect_leaks=0 OMP_NUM_THREADS=1 "$build/bin/wcmps" run "$root/tests/data/scenes/tiny_collapse.json" \
  -o "$restart_run" --max-steps 4 --set output.checkpoint.at_end=true --quiet >> "$log" 2>&1 ||
  { tail -n 20 "$log"; fail "the seed run for fuzz_checkpoint failed ($log)"; }
cp "$restart_run/checkpoints/checkpoint_000004.wcp" "$seeds/tiny_collapse_000004.wcp"
# Its body (less magic, version and checksum) for pass (b), which frames it with a valid checksum:
# the mutants of this one reach the restore pass, where a mutant of the whole file fails its checksum.
tail -c +13 "$seeds/tiny_collapse_000004.wcp" | head -c -8 > "$seeds/tiny_collapse_000004.body"
export WCMPS_FUZZ_RESTART_OUT="$restart_run"

# The checkpoint target's files: in a folder of this run on a tmpfs where there is one.
work="$(mktemp -d "$( [ -w /dev/shm ] && echo /dev/shm || echo "${TMPDIR:-/tmp}")/wcmps_fuzz.XXXXXX")"
export WCMPS_FUZZ_TMPDIR="$work"
export OMP_NUM_THREADS=1
export ASAN_OPTIONS="${ASAN_OPTIONS:-abort_on_error=0:detect_stack_use_after_return=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1}"
symbolizer="$(command -v llvm-symbolizer-14 || command -v llvm-symbolizer || true)"
[ -n "$symbolizer" ] && export ASAN_SYMBOLIZER_PATH="$symbolizer"

run_fuzzer() {  # name, max_len, seed folders...
  local name="$1" max_len="$2"
  shift 2
  local corpus="$build/fuzz-corpus/$name" findings="$build/fuzz-findings/$name"
  mkdir -p "$corpus" "$findings"
  local stamp="$work/$name.started" rc=0
  touch "$stamp"
  "$build/bin/$name" -max_total_time="$seconds" -max_len="$max_len" -timeout=10 -rss_limit_mb=2048 \
    -print_final_stats=1 -artifact_prefix="$findings/" "$corpus" "$@" > "$build/$name.log" 2>&1 || rc=$?
  local found  # the reproducers of this run (those of earlier runs stay beside them)
  found="$(find "$findings" -type f -newer "$stamp" | sort | head -n 1)"
  if [ "$rc" -ne 0 ] || [ -n "$found" ]; then
    local first  # the report from its first line (sanitizer, libFuzzer, std::terminate), else the log's end
    first="$(grep -n -m 1 -E '==[0-9]+==ERROR|runtime error:|ERROR: libFuzzer|terminate called|fuzz_[a-z]+: ' \
      "$build/$name.log" | cut -d: -f1 || true)"
    if [ -n "$first" ]; then sed -n "${first},$((first + 60))p" "$build/$name.log"; else tail -n 60 "$build/$name.log"; fi
    echo "FAIL: $name: a finding (exit $rc); log $build/$name.log"
    [ -n "$found" ] && echo "reproducer: $found" && echo "replay: $build/bin/$name $found"
    exit 1
  fi
  echo "ok: $name ran ${seconds} s without a finding: $(grep -o 'stat::number_of_executed_units: *[0-9]*' \
    "$build/$name.log" | grep -o '[0-9]*$' || echo '?') inputs, corpus $(find "$corpus" -type f | wc -l) files"
}

run_fuzzer fuzz_scene 65536 "$root/configs" "$root/tests/data/scenes" "$root/tests/fuzz/seeds/scene"
run_fuzzer fuzz_checkpoint 131072 "$seeds"
echo "ok: the fuzz targets built and ran without a finding ($((SECONDS - start)) s in all)"
