#!/usr/bin/env bash
# Fails when a tracked C++ file is not formatted by the root .clang-format.
set -euo pipefail
cd "$(dirname "$0")/.."
mapfile -t files < <(git ls-files '*.cpp' '*.hpp' '*.h' '*.cc')
if ((${#files[@]} == 0)); then
  echo "check-format: no C++ files tracked"
  exit 0
fi
if ! clang-format --dry-run -Werror "${files[@]}" 2>/tmp/clang-format-$$.log; then
  grep -o '^[^:]*\.[ch]pp' /tmp/clang-format-$$.log | sort -u | sed 's/^/needs clang-format: /'
  rm -f /tmp/clang-format-$$.log
  exit 1
fi
rm -f /tmp/clang-format-$$.log
echo "check-format: ${#files[@]} files formatted"
