#!/usr/bin/env bash
# scripts/sanitize.sh — the whole test suite under AddressSanitizer + UndefinedBehaviorSanitizer, then
# a short run of every libFuzzer target, all from one clang build directory (default build-asan/):
# the modules are built once with ASan + UBSan (loaders also with fuzzer coverage), and both the
# gtest binaries and the fuzzers link them. CI runs this after the Release suite (scripts/test.sh with
# MD3R_SANITIZE_CI=1). Any sanitizer report, test failure or fuzzer finding makes it exit non-zero.
# Usage: scripts/sanitize.sh [build-dir]. Env: MD3R_FUZZ_SMOKE_SECONDS (per fuzzer, default 20; 0 skips),
# MD3R_JOBS (parallel build/test jobs, default nproc), MD3R_FUZZ_JOBS (fuzzers at once, default MD3R_JOBS).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bdir="${1:-$root/build-asan}"
jobs="${MD3R_JOBS:-$(nproc)}"
if ! grep -qs 'MD3R_FUZZ:BOOL=ON' "$bdir/CMakeCache.txt"; then
  rm -rf "$bdir"  # an older gcc sanitizer build here: start over with clang
  CC=clang CXX=clang++ cmake -S "$root" -B "$bdir" -G Ninja -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g1" \
    -DMD3R_SANITIZE=ON -DMD3R_FUZZ=ON -DMD3R_BUILD_BENCH=OFF >/dev/null
fi
cmake --build "$bdir" -j "$jobs"
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$root/scripts/lsan-suppressions.txt:print_suppressions=0}"
(cd "$bdir" && ctest --output-on-failure -j "$jobs")
secs="${MD3R_FUZZ_SMOKE_SECONDS:-20}"
if [ "$secs" -gt 0 ]; then
  unset ASAN_OPTIONS UBSAN_OPTIONS LSAN_OPTIONS  # fuzz.sh sets the fuzzers' own
  export MD3R_FUZZ_JOBS="${MD3R_FUZZ_JOBS:-$jobs}"  # fuzzers side by side (fuzz.sh caps it at 2)
  "$root/scripts/fuzz-smoke.sh" "$secs" "$bdir"
fi
echo "sanitize: whole suite and fuzz smoke passed under ASan + UBSan"
