#!/usr/bin/env bash
# The tree is formatted by its .clang-format: every tracked C++ file is unchanged by clang-format.
# Exit 0: formatted; 1: some file is not (the files are named, with the command that formats
# them); 77: no clang-format on this machine (skipped; Debian's clang-format package is the one
# the tree was formatted with).
set -euo pipefail
cd "$(dirname "$0")/../.."
if ! command -v clang-format > /dev/null; then
  echo "SKIP: clang-format is not installed"
  exit 77
fi
mapfile -t files < <(git ls-files '*.cpp' '*.hpp' 2>/dev/null || find core plugins drivers tests bench examples -name '*.[ch]pp')
# One run over every file; clang-format names each file it would change.
mapfile -t bad < <(clang-format --dry-run "${files[@]}" 2>&1 | grep -o '^[^:]*\.[ch]pp' | sort -u)
if [ ${#bad[@]} -gt 0 ]; then
  echo "FAIL: not formatted by .clang-format ($(clang-format --version)):"
  printf '  %s\n' "${bad[@]}"
  echo "format them with: clang-format -i ${bad[*]}"
  exit 1
fi
echo "ok: every C++ file is formatted"
