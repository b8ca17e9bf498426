#!/usr/bin/env bash
# tests/bench/bench_flicker.sh — issue 16's flicker target on a real turntable (docs/denoiser.md,
# "Flicker on a turntable"): the demo turntable (scenes/turntable.toml, the camera orbiting 7.5° a
# frame, a visible ground instead of the shadow catcher) rendered twice, seeds 1 and 2, at 16 spp
# with --denoise and at 256 spp; the 16-spp sequences also denoised with `md3render denoise
# --temporal`. bench_flicker measures each pair of sequences on the static ground: raw 16 spp, the
# frames denoised alone, the temporal pass, and raw 256 spp, and the script prints each against raw
# 256 spp (the target: <= 1).
#   tests/bench/bench_flicker.sh [BUILD_DIR]    (report also in BUILD_DIR/bench-flicker/report.md)
# Environment: RES (default 240x180; the scene's own 480x360 takes ~4x as long), FRAMES (1-48),
# SPP (16), REF_SPP (256), ADAPTIVE=1 (the 16-spp frames with the adaptive budget recipe of
# docs/denoiser.md instead of uniform 16 spp: cap 256, min 6, threshold THRESHOLD, default 0.065
# at 240x180, which gives about 16 spp). ~12 minutes on 2 cores at the defaults.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${1:-$root/build}"
. "$root/tests/bench/bench_common.sh"
flick="$build/tests/bench/bench_flicker"
[ -x "$flick" ] || { echo "bench_flicker.sh: build bench_flicker first (make -C $build bench_flicker)" >&2; exit 1; }
res="${RES:-240x180}"; frames="${FRAMES:-1-48}"; spp="${SPP:-16}"; ref_spp="${REF_SPP:-256}"
first="${frames%-*}"; last="${frames#*-}"
out="$build/bench-flicker"; rm -rf "$out"; mkdir -p "$out"
common=("$root/scenes/turntable.toml" --res "$res" --frames "$frames" --set ground.shadow_catcher=false --denoise
        --no-preview --no-report)
if [ "${ADAPTIVE:-0}" = 1 ]; then
  low=(--spp 256 --set render.adaptive=true --set render.min_spp=6 --set render.noise_threshold="${THRESHOLD:-0.065}")
  low_name="adaptive budget (min 6, threshold ${THRESHOLD:-0.065})"
else
  low=(--spp "$spp" --set render.adaptive=false); low_name="uniform $spp spp"
fi
for s in 1 2; do
  "$md3r" render "${common[@]}" "${low[@]}" --set render.seed=$s --out "$out/low_s$s.####.exr" >"$out/low_s$s.log" 2>&1
  "$md3r" denoise "$out/low_s$s.####.exr" --frames "$frames" --temporal --out "$out/temporal_s$s.####.exr" \
    >"$out/temporal_s$s.log" 2>&1
  "$md3r" render "${common[@]}" --spp "$ref_spp" --set render.adaptive=false --set render.seed=$s \
    --out "$out/ref_s$s.####.exr" >"$out/ref_s$s.log" 2>&1
done
# measure NAME PATTERN_STEM PREFIX: bench_flicker's line for both seeds' sequences.
measure() { "$flick" "$out/$2_s1.####.exr" "$out/$2_s2.####.exr" "$first" "$last" --prefix "$3"; }
field() { sed -n "s/.*$1 \([0-9.]*\).*/\1/p"; }
declare -A LINE
LINE[raw]="$(measure raw low noisy.)"
LINE[spatial]="$(measure spatial low "")"
LINE[temporal]="$(measure temporal temporal "")"
LINE[ref]="$(measure ref ref noisy.)"
mean_spp=$(sidecar_field mean_spp "$out"/low_s1.*.json 2>/dev/null | awk '{s += $1} END {if (NR) printf "%.1f", s / NR; else print "?"}')
report="$out/report.md"
ref_flicker=$(echo "${LINE[ref]}" | field "static ground: flicker")
{
  echo "flicker on the turntable's static ground: $(host_line)"
  echo "scenes/turntable.toml at $res, frames $frames, ground.shadow_catcher=false; low: $low_name (mean $mean_spp spp); reference: raw $ref_spp spp"
  echo
  echo "| sequence | flicker | vs raw $ref_spp spp | lit ground | in the shadows | per-frame noise |"
  echo "|---|---:|---:|---:|---:|---:|"
  for k in raw spatial temporal ref; do
    case $k in raw) name="raw, low";; spatial) name="denoised alone (render --denoise)";;
      temporal) name="denoised, --temporal";; ref) name="raw $ref_spp spp";; esac
    l="${LINE[$k]}"
    f=$(echo "$l" | field "static ground: flicker")
    awk -v n="$name" -v f="$f" -v r="$ref_flicker" -v lit="$(echo "$l" | sed -n 's/.*lit [0-9]*: flicker \([0-9.]*\).*/\1/p')" \
      -v sh="$(echo "$l" | sed -n 's/.*shadows [0-9]*: flicker \([0-9.]*\).*/\1/p')" -v no="$(echo "$l" | field "per-frame noise")" \
      'BEGIN {printf "| %s | %.5f | %.2f | %.5f | %.5f | %.5f |\n", n, f, f / r, lit, sh, no}'
  done
  echo
  echo "bench_flicker: RMS over the static ground of the difference between the two seeds' frame-to-frame"
  echo "differences (each along the motion vectors, bilinear in the next frame) / sqrt 2; docs/denoiser.md."
} >"$report"
cat "$report"
