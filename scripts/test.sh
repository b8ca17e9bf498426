#!/usr/bin/env bash
# Quick-start command 2: set up, build (Release) and run the whole test suite.
# With MD3R_SANITIZE_CI=1 (what .ci/run does) the whole suite then runs again under AddressSanitizer +
# UndefinedBehaviorSanitizer in a second (clang) build directory, followed by a short run of every
# fuzzer (scripts/sanitize.sh).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/setup.sh"
"$root/scripts/build.sh" "$root/build"
(cd "$root/build" && ctest --output-on-failure -j "${MD3R_JOBS:-$(nproc)}")
if [ "${MD3R_SANITIZE_CI:-0}" = "1" ]; then "$root/scripts/sanitize.sh"; fi
echo "test: all tests passed"
