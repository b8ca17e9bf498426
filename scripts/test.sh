#!/usr/bin/env bash
# Quick-start command 2: set up, build (Release) and run the whole test suite.
# With MD3R_SANITIZE_CI=1 (CI sets it) the unit, render and CLI tests also run in a second build
# under AddressSanitizer + UndefinedBehaviorSanitizer (the two farm shell tests, which only drive
# the same binary through batches and a local Slurm, run in the Release build only).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/setup.sh"
"$root/scripts/build.sh" "$root/build"
(cd "$root/build" && ctest --output-on-failure -j "${MD3R_JOBS:-$(nproc)}")
if [ "${MD3R_SANITIZE_CI:-0}" = "1" ]; then
  "$root/scripts/build.sh" "$root/build-asan" -DMD3R_SANITIZE=ON -DMD3R_BUILD_BENCH=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo
  (cd "$root/build-asan" && ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
     ctest --output-on-failure -j "${MD3R_JOBS:-$(nproc)}" -E '^farm\.(kill|slurm)$')
fi
echo "test: all tests passed"
