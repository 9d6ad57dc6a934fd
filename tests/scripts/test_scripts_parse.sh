#!/usr/bin/env bash
# Every Python and shell script of scripts/, bench/ and .ci/ parses: a script that a closing note or
# docs/ quotes as the command behind a figure must at least compile (python3's own compiler, into a
# throw-away folder; bash -n). Exit 0: all parse; 1: some do not (named, with the error).
set -euo pipefail
cd "$(dirname "$0")/../.."
mapfile -t py < <(git ls-files 'scripts/*.py' 'bench/*.py' 2>/dev/null || find scripts bench -name '*.py')
mapfile -t sh < <(git ls-files 'scripts/*.sh' 'bench/*.sh' '.ci/*' 'tests/scripts/*.sh' 2>/dev/null ||
  find scripts bench .ci tests/scripts -name '*.sh')
cache=$(mktemp -d)
trap 'rm -rf "$cache"' EXIT
bad=0
for f in "${py[@]}"; do
  if ! out=$(PYTHONPYCACHEPREFIX="$cache" python3 -m py_compile "$f" 2>&1); then
    echo "FAIL: $f: $out"
    bad=1
  fi
done
for f in "${sh[@]}"; do
  head -n 1 "$f" | grep -q 'bash\|sh$' || continue  # .ci/ may hold files that are not scripts
  if ! out=$(bash -n "$f" 2>&1); then
    echo "FAIL: $f: $out"
    bad=1
  fi
done
[ ${#py[@]} -gt 0 ] && [ ${#sh[@]} -gt 0 ] || { echo "FAIL: no script found"; exit 1; }
[ $bad -eq 0 ] && echo "ok: ${#py[@]} Python and ${#sh[@]} shell scripts parse"
exit $bad
