#!/usr/bin/env bash
# tests/docs/material_tests_exist.sh — docs/material.md pins each statement to tests, written as ctest
# names in brackets: [`group.Suite.Name`, `group.Suite.*`]. Fail when a named test (or, for `*`, any
# test of the suite) is not defined in that group's sources (tests/unit/<group>_*_test.cpp, or
# tests/render/ for group render), or when the document names fewer than 15.
# Usage: material_tests_exist.sh <repo root>
set -euo pipefail
root="$1"
doc="$root/docs/material.md"
n=0; missing=0
while read -r ref; do
  group="${ref%%.*}"; rest="${ref#*.}"; suite="${rest%%.*}"; name="${rest#*.}"
  if [ "$group" = render ]; then srcs=("$root"/tests/render/*_test.cpp); else srcs=("$root"/tests/unit/"$group"_*_test.cpp); fi
  [ "$name" = "*" ] && name='[A-Za-z0-9_]+'
  n=$((n + 1))
  grep -Eqh "TEST(_F|_P)?\(\s*$suite,\s*$name\)" "${srcs[@]}" 2>/dev/null ||
    { echo "docs/material.md: $ref not found in group '$group'"; missing=$((missing + 1)); }
done < <(grep -oE '`[a-z0-9]+\.[A-Z][A-Za-z0-9]*\.([A-Za-z0-9_]+|\*)`' "$doc" | tr -d '`' | sort -u)
echo "docs/material.md: $n test references checked, $missing missing"
[ "$n" -ge 15 ] || { echo "expected at least 15 test references"; exit 1; }
[ "$missing" -eq 0 ]
