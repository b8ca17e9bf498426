#!/usr/bin/env bash
# tests/bench/bench_scaling.sh — scaling (docs/performance.md, "The benchmark suite"): bench-still
# (scenes/bench-still.toml) around 640x360 / 16 spp / 2 threads, one axis at a time: pixels
# (320x180, 640x360, 1280x720), spp (16, 64), threads (1, 2), REPS times interleaved. Prints median
# frame seconds (the batch's frame wall time, render + EXR), render seconds, CPU seconds, the
# render and CPU nanoseconds per pixel-sample and the ratios to the 640x360 / 16 spp / 2 thread base.
#   tests/bench/bench_scaling.sh [BUILD_DIR] [REPS]    (report also in BUILD_DIR/bench-scaling/report.md)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${1:-$root/build}"; reps="${2:-2}"
. "$root/tests/bench/bench_common.sh"
out="$build/bench-scaling"; rm -rf "$out"; mkdir -p "$out"
configs=("320x180 16 2" "640x360 16 2" "1280x720 16 2" "640x360 64 2" "640x360 16 1")
declare -A SEC REN CPU
for r in $(seq "$reps"); do
  for c in "${configs[@]}"; do
    read -r res spp thr <<<"$c"
    k="$res/$spp/$thr"
    "$md3r" render "$root/scenes/bench-still.toml" --res "$res" --spp "$spp" --threads "$thr" --no-preview --no-report \
      --out "$out/s.####.exr" >"$out/last.log" 2>&1
    j="$out/s.0001.exr.json"
    SEC[$k]+="$(sidecar_field seconds "$j") "; REN[$k]+="$(sidecar_field render_seconds "$j") "; CPU[$k]+="$(sidecar_field cpu_seconds "$j") "
  done
done
med() { printf '%s\n' $1 | median; }
report="$out/report.md"
{
  echo "scaling (bench-still): $(host_line)"
  echo "$reps repetition(s) per configuration, interleaved; medians"
  echo
  echo "| resolution | spp | threads | frame s | render s | CPU s | ns per pixel-sample (render) | CPU ns per pixel-sample | frame s vs base | work vs base |"
  echo "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
} >"$report"
base=$(med "${SEC[640x360/16/2]}")
for c in "${configs[@]}"; do
  read -r res spp thr <<<"$c"
  k="$res/$spp/$thr"
  awk -v res="$res" -v spp="$spp" -v thr="$thr" -v s="$(med "${SEC[$k]}")" -v rs="$(med "${REN[$k]}")" -v cs="$(med "${CPU[$k]}")" -v b="$base" 'BEGIN {
    split(res, d, "x"); ps = d[1] * d[2] * spp; work = ps / (640 * 360 * 16);
    printf "| %s | %d | %d | %.3f | %.3f | %.3f | %.1f | %.1f | %.2f | %.2f |\n", res, spp, thr, s, rs, cs, rs * 1e9 / ps, cs * 1e9 / ps, s / b, work }' >>"$report"
done
one=$(med "${SEC[640x360/16/1]}")
awk -v a="$one" -v b="$base" 'BEGIN {printf "\n2 threads vs 1 at 640x360, 16 spp: %.2f x faster (frame seconds)\n", a / b}' >>"$report"
cat "$report"
