#!/usr/bin/env bash
# Quick-start command 2: set up, build (Release) and run the whole test suite.
# With MD3R_SANITIZE_CI=1 (what .ci/run does) the tests of every parser of untrusted input (labels
# base, vfs, md3, q3, scene, image, gltf, hostile — incl. truncated/flipped real MD3s) also
# run in a second build under AddressSanitizer + UndefinedBehaviorSanitizer. The whole suite under
# sanitizers: scripts/build.sh build-asan -DMD3R_SANITIZE=ON && (cd build-asan && ctest).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/setup.sh"
"$root/scripts/build.sh" "$root/build"
(cd "$root/build" && ctest --output-on-failure -j "${MD3R_JOBS:-$(nproc)}")
if [ "${MD3R_SANITIZE_CI:-0}" = "1" ]; then
  cmake -S "$root" -B "$root/build-asan" -DMD3R_SANITIZE=ON -DMD3R_BUILD_BENCH=OFF -DCMAKE_BUILD_TYPE=Debug \
        -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g1" >/dev/null
  cmake --build "$root/build-asan" --target loader_tests -j "${MD3R_JOBS:-$(nproc)}"
  (cd "$root/build-asan" && ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
     ctest --output-on-failure -j "${MD3R_JOBS:-$(nproc)}" -L '^(base|vfs|md3|q3|scene|image|gltf|hostile)$')
fi
echo "test: all tests passed"
