#!/usr/bin/env bash
# Configures and builds md3render. Usage: scripts/build.sh [build-dir] [extra cmake args...]
# Default: build/ in Release. MD3R_JOBS overrides the parallel job count.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bdir="${1:-$root/build}"; shift || true
cmake -S "$root" -B "$bdir" -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
cmake --build "$bdir" -j "${MD3R_JOBS:-$(nproc)}"
