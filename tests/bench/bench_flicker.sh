#!/usr/bin/env bash
# tests/bench/bench_flicker.sh — issue 16's flicker target on a real turntable (docs/denoiser.md,
# "Flicker on a turntable"): the demo turntable (scenes/turntable.toml, the camera orbiting 7.5° a
# frame, a visible ground instead of the shadow catcher) rendered twice, seeds 1 and 2: at uniform
# 16 spp and at an adaptive 16-spp budget (cap 256, min_spp MIN_SPP, threshold THRESHOLD), both
# with --denoise and then also `md3render denoise --temporal`, and at uniform 256 spp. bench_flicker
# measures each pair of sequences on the static ground, and the script prints each against raw 256
# spp (the target: <= 1).
#   tests/bench/bench_flicker.sh [BUILD_DIR]    (report also in BUILD_DIR/bench-flicker/report.md)
# Environment: RES (default: the scene's own 480x360, ~50 minutes on 2 cores; RES=240x180 takes
# ~15), FRAMES (1-48), SPP (16), REF_SPP (256), MIN_SPP (6), THRESHOLD (0.047: 16.35 spp on average
# at 480x360; 0.065 gives about 16 at 240x180).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${1:-$root/build}"
. "$root/tests/bench/bench_common.sh"
flick="$build/tests/bench/bench_flicker"
[ -x "$flick" ] || { echo "bench_flicker.sh: build bench_flicker first (make -C $build bench_flicker)" >&2; exit 1; }
frames="${FRAMES:-1-48}"; spp="${SPP:-16}"; ref_spp="${REF_SPP:-256}"
min_spp="${MIN_SPP:-6}"; threshold="${THRESHOLD:-0.047}"
first="${frames%-*}"; last="${frames#*-}"
out="$build/bench-flicker"; rm -rf "$out"; mkdir -p "$out"
common=("$root/scenes/turntable.toml" ${RES:+--res "$RES"} --frames "$frames" --set ground.shadow_catcher=false
        --denoise --no-preview --no-report)
uniform=(--spp "$spp" --set render.adaptive=false)
budget=(--spp 256 --set render.adaptive=true --set render.min_spp="$min_spp" --set render.noise_threshold="$threshold")
for s in 1 2; do
  for kind in uniform budget; do
    if [ $kind = uniform ]; then opts=("${uniform[@]}"); else opts=("${budget[@]}"); fi
    "$md3r" render "${common[@]}" "${opts[@]}" --set render.seed=$s --out "$out/$kind.s$s.####.exr" >"$out/$kind.s$s.log" 2>&1
    "$md3r" denoise "$out/$kind.s$s.####.exr" --frames "$frames" --temporal --out "$out/$kind-temporal.s$s.####.exr" \
      >"$out/$kind-temporal.s$s.log" 2>&1
  done
  "$md3r" render "${common[@]}" --spp "$ref_spp" --set render.adaptive=false --set render.seed=$s \
    --out "$out/ref.s$s.####.exr" >"$out/ref.s$s.log" 2>&1
done
# measure STEM PREFIX: bench_flicker's line for both seeds' sequences.
measure() { "$flick" "$out/$1.s1.####.exr" "$out/$1.s2.####.exr" "$first" "$last" --prefix "$2"; }
after() { sed -n "s/.*$1 \([0-9.]*\).*/\1/p"; }
mean_spp() { sidecar_field mean_spp "$out/$1".s1.*.json | awk '{s += $1} END {printf "%.1f", s / NR}'; }
ref_line="$(measure ref noisy.)"
ref_flicker=$(echo "$ref_line" | after "static ground: flicker")
report="$out/report.md"
{
  echo "flicker on the turntable's static ground: $(host_line)"
  echo "scenes/turntable.toml at ${RES:-its own resolution}, frames $frames, ground.shadow_catcher=false, seeds 1 and 2"
  echo
  echo "| sequence | mean spp | flicker | vs raw $ref_spp spp | lit ground | in the shadows | per-frame noise |"
  echo "|---|---:|---:|---:|---:|---:|---:|"
  row() {  # NAME SPP LINE
    awk -v n="$1" -v spp="$2" -v r="$ref_flicker" \
      -v f="$(echo "$3" | after "static ground: flicker")" -v no="$(echo "$3" | after "per-frame noise")" \
      -v lit="$(echo "$3" | after "lit [0-9]*: flicker")" -v sh="$(echo "$3" | after "shadows [0-9]*: flicker")" \
      'BEGIN {printf "| %s | %s | %.5f | %.2f | %.5f | %.5f | %.5f |\n", n, spp, f, f / r, lit, sh, no}'
  }
  row "raw, uniform $spp spp" "$spp" "$(measure uniform noisy.)"
  row "denoised alone (render --denoise), uniform" "$spp" "$(measure uniform "")"
  row "denoised, --temporal, uniform" "$spp" "$(measure uniform-temporal "")"
  row "denoised alone, budget (min $min_spp, threshold $threshold)" "$(mean_spp budget)" "$(measure budget "")"
  row "denoised, --temporal, budget" "$(mean_spp budget)" "$(measure budget-temporal "")"
  row "raw $ref_spp spp" "$ref_spp" "$ref_line"
  echo
  echo "bench_flicker: RMS over the static ground of the difference between the two seeds' frame-to-frame"
  echo "differences (each along the motion vectors, bilinear in the next frame) / sqrt 2; docs/denoiser.md."
} >"$report"
cat "$report"
