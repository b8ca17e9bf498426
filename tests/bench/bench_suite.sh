#!/usr/bin/env bash
# tests/bench/bench_suite.sh — the whole benchmark suite of issue 13 in one command (docs/performance.md,
# "The benchmark suite"): bench-still side by side with Cycles (bench_peer.sh), bench-anim, bench-crowd,
# bench-limit, scaling and issue 16's flicker on a turntable, one after the other; each part also
# runs alone and writes BUILD_DIR/bench-<part>/report.md. REPS is passed to every part (default: each part's own).
#   tests/bench/bench_suite.sh [BUILD_DIR] [REPS]
# Environment: PARTS ("peer anim crowd limit scaling flicker"), and each part's own variables.
set -uo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
build="${1:-$here/../../build}"
status=0
for part in ${PARTS:-peer anim crowd limit scaling flicker}; do
  echo "== bench-$part"
  "$here/bench_$part.sh" "$build" ${2:+"$2"} || { echo "bench-$part FAILED" >&2; status=1; }
done
exit $status
