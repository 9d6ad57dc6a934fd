#!/usr/bin/env bash
# The plugin SDK end to end, as a user outside the wcmps tree would use it:
#   1. `cmake --install` of this build into a temporary prefix: the driver, the core, the built-in
#      plugins each with its manifest, the headers (wcmps/sdk.hpp) and the CMake package;
#   2. examples/custom_rheology configured against that prefix with find_package(wcmps) and built
#      with wcmps_add_plugin: the plugin and its manifest;
#   3. the example's scene run by the installed driver with the plugin folder in plugin_paths,
#      and its result checked against the Cross law (examples/custom_rheology/check_result.py);
#   4. the rheology contract (wcmps plugins cross --contract): kept by the scene's parameters,
#      broken (a stress that falls with the shear rate) by rate_index = 2 with eta_0 = 10 eta_inf;
#   5. the same example configured with -ffast-math: refused at configure time.
# Usage: tests/scripts/test_sdk_example.sh BUILD_DIR      (exit 0: all passed)
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
build="$(cd "${1:?usage: test_sdk_example.sh BUILD_DIR}" && pwd)"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
prefix="$tmp/prefix"
fail() { echo "FAIL: $*"; exit 1; }

cmake --install "$build" --prefix "$prefix" > "$tmp/install.log" 2>&1 || { cat "$tmp/install.log"; fail "cmake --install"; }
for f in bin/wcmps lib/libwcmps_core.so include/wcmps/sdk.hpp lib/cmake/wcmps/wcmpsConfig.cmake \
         lib/cmake/wcmps/wcmps_add_plugin.cmake lib/wcmps/plugins/libwcmps_newtonian.so \
         lib/wcmps/plugins/libwcmps_newtonian.manifest.json; do
  [ -e "$prefix/$f" ] || fail "the install has no $f"
done
echo "ok: installed into $prefix"

example="$tmp/example"
cmake -S "$root/examples/custom_rheology" -B "$example" -DCMAKE_PREFIX_PATH="$prefix" > "$tmp/configure.log" 2>&1 ||
  { cat "$tmp/configure.log"; fail "the example does not configure against the installed SDK"; }
cmake --build "$example" -j 2 > "$tmp/build.log" 2>&1 || { cat "$tmp/build.log"; fail "the example does not build"; }
[ -f "$example/libcross_rheology.so" ] || fail "no libcross_rheology.so"
[ -f "$example/libcross_rheology.manifest.json" ] || fail "no manifest beside the plugin"
grep -q '"name": "cross"' "$example/libcross_rheology.manifest.json" || fail "the manifest does not list the model cross"
echo "ok: the example plugin builds against the installed SDK, with its manifest"

out="$tmp/out"
"$prefix/bin/wcmps" run "$root/examples/custom_rheology/scene.json" -o "$out" --quiet --threads 2 \
  --set "plugin_paths=[\"$example\"]" > "$tmp/run.log" 2>&1 || { cat "$tmp/run.log"; fail "the example scene does not run"; }
grep -q "libcross_rheology.so" "$out/resolved_scene.json" || fail "the run does not record the example plugin"
python3 "$root/examples/custom_rheology/check_result.py" "$out" || fail "the result does not follow the Cross law"
echo "ok: the installed driver runs the scene with the example plugin, and the result follows the law"

WCMPS_PLUGIN_PATH="$example" "$prefix/bin/wcmps" plugins cross \
  --contract '{"eta_0": 10, "eta_inf": 1, "time_constant": 0.1, "rate_index": 1}' > "$tmp/contract.log" 2>&1 ||
  { cat "$tmp/contract.log"; fail "the example's law breaks the rheology contract"; }
grep -q "keeps the rheology contract" "$tmp/contract.log" || { cat "$tmp/contract.log"; fail "no verdict of the contract"; }
rc=0
WCMPS_PLUGIN_PATH="$example" "$prefix/bin/wcmps" plugins cross \
  --contract '{"eta_0": 10, "eta_inf": 1, "time_constant": 0.1, "rate_index": 2}' > "$tmp/broken.log" 2>&1 || rc=$?
[ "$rc" = 3 ] || { cat "$tmp/broken.log"; fail "a falling flow curve passed the contract (exit $rc, expected 3)"; }
grep -q "BROKEN: stress 2 eta ||E'|| non-decreasing" "$tmp/broken.log" || { cat "$tmp/broken.log"; fail "the violation is not named"; }
echo "ok: the contract check passes the example's law and catches a falling flow curve"

if cmake -S "$root/examples/custom_rheology" -B "$tmp/fast" -DCMAKE_PREFIX_PATH="$prefix" \
     -DCMAKE_CXX_FLAGS=-ffast-math > "$tmp/fast.log" 2>&1; then
  fail "a plugin configured with -ffast-math was accepted"
fi
grep -q "ffast-math" "$tmp/fast.log" || { cat "$tmp/fast.log"; fail "the refusal does not name -ffast-math"; }
echo "ok: -ffast-math is refused at configure time"
