#!/usr/bin/env bash
# Every doctest case name is one CTest can run. doctest_discover_tests registers each case under
# its name, and CTest cuts a name at ';': the cut name then selects no case, and the test "passes"
# without running anything. Exit 0: every name is safe; 1: the offending cases are listed.
set -euo pipefail
cd "$(dirname "$0")/../.."
mapfile -t bad < <(grep -rnE 'TEST_CASE\("[^"]*;' tests --include='*.cpp' || true)
if [ ${#bad[@]} -gt 0 ]; then
  echo "FAIL: test case names with ';' (CTest would run none of them):"
  printf '  %s\n' "${bad[@]}"
  exit 1
fi
echo "ok: no test case name has a ';'"
