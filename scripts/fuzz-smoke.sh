#!/usr/bin/env bash
# scripts/fuzz-smoke.sh — CI smoke test of the parsers: build every libFuzzer target (clang,
# ASan+UBSan) in a build dir, run each for N seconds (default 20) on the seeds, exit non-zero on any
# crash, leak, timeout, out-of-memory or invariant failure. Usage: scripts/fuzz-smoke.sh [seconds] [build-dir]
# Default build dir: <repo>/build-fuzz-smoke (fresh dirs work; an existing one is reused).
set -euo pipefail
{ # the whole script is parsed before it runs, so editing it during a long run is safe
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
secs="${1:-20}"
export MD3R_FUZZ_BUILD="${2:-$root/build-fuzz-smoke}"
mkdir -p "$MD3R_FUZZ_BUILD"
rm -rf "$MD3R_FUZZ_BUILD/artifacts"  # findings of earlier runs must not fail (or hide) this one
start=$(date +%s)
status=0
"$root/scripts/fuzz.sh" "$secs" || status=$?
echo "fuzz-smoke: $(( $(date +%s) - start ))s in total, status $status" >&2
if [ "$status" -ne 0 ]; then
  for d in "$MD3R_FUZZ_BUILD"/artifacts/*/; do
    for f in "$d"*; do [ -f "$f" ] && echo "fuzz-smoke: finding $f" >&2; done
  done
fi
exit "$status"
}
