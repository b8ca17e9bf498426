#!/usr/bin/env bash
# tests/docs/limits_tests_exist.sh — docs/limits.md names, for every bound, the test that proves it
# (`file.cpp: Suite.Test`). Fail when a named test does not exist in that file (renamed or deleted
# tests must not leave the document pointing at nothing), or when the document names no tests.
# Usage: limits_tests_exist.sh <repo root>
set -euo pipefail
root="$1"
doc="$root/docs/limits.md"
n=0; missing=0
# Every "name_test.cpp: A.B, C.D; other_test.cpp: E.F" group in the document.
while read -r file tests; do
  src="$root/tests/unit/$file"
  [ -f "$src" ] || src="$root/tests/render/$file"
  if [ ! -f "$src" ]; then echo "docs/limits.md names $file, which is not in tests/unit or tests/render"; missing=$((missing + 1)); continue; fi
  for t in $tests; do
    suite="${t%%.*}"; name="${t#*.}"
    n=$((n + 1))
    grep -Eq "TEST(_F|_P)?\(\s*$suite,\s*$name\)" "$src" || { echo "docs/limits.md: $file: $t not found"; missing=$((missing + 1)); }
  done
done < <(grep -oE '[a-z0-9_]+_test\.cpp: [A-Z][A-Za-z0-9]*\.[A-Za-z0-9_]+(, [A-Z][A-Za-z0-9]*\.[A-Za-z0-9_]+)*' "$doc" |
         sed -E 's/: /\t/; s/, / /g' | tr '\t' ' ')
echo "docs/limits.md: $n test references checked, $missing missing"
[ "$n" -ge 50 ] || { echo "expected at least 50 test references"; exit 1; }
[ "$missing" -eq 0 ]
