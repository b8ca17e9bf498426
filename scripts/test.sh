#!/usr/bin/env bash
# Quick-start command 2: set up, build (Release) and run the whole test suite.
# Also builds and runs the suite under ASan+UBSan when MD3R_SANITIZE_CI=1.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/setup.sh"
"$root/scripts/build.sh" "$root/build"
(cd "$root/build" && ctest --output-on-failure -j "${MD3R_JOBS:-$(nproc)}")
if [ "${MD3R_SANITIZE_CI:-0}" = "1" ]; then
  "$root/scripts/build.sh" "$root/build-asan" -DMD3R_SANITIZE=ON -DMD3R_BUILD_BENCH=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo
  (cd "$root/build-asan" && ASAN_OPTIONS=detect_leaks=1 ctest --output-on-failure -j "${MD3R_JOBS:-$(nproc)}" -LE slow)
fi
echo "test: all tests passed"
