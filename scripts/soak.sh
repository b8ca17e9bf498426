#!/usr/bin/env bash
# scripts/soak.sh [build-dir] [frames] [kills] [seed] — the full farm soak: a 200-frame batch killed 24
# times at seeded random moments (SIGKILL or SIGTERM) and resumed until done; every frame must equal
# a clean render (tests/farm/soak_test.sh; ctest's farm.soak is the CI-sized run). Needs a build
# (scripts/build.sh) and idiff.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bdir="${1:-$root/build}"
exec bash "$root/tests/farm/soak_test.sh" "$bdir/renderer/cli/md3render" "$root/tests/farm" "$bdir/soak-full" \
  "${2:-200}" "${3:-24}" "${4:-17}"
