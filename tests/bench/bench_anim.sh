#!/usr/bin/env bash
# tests/bench/bench_anim.sh — bench-anim (docs/performance.md, "The benchmark suite"): 24 frames of
# sergei running (tests/bench/bench-anim.toml: LEGS_RUN + TORSO_STAND, bench-still's setup) at
# 640x360, 16 spp, without and with 3-step deformation motion blur (shutter [-0.25, 0.25] frames),
# two seeds each, REPS times, A/B interleaved with Cycles (tests/bench/peer/cycles_anim.py, one glTF
# export per frame, NO deformation blur on that side). Prints medians over frames and repetitions:
# seconds per frame (md3render: the batch's frame wall time = pose + BVH + render + EXR; Cycles: the
# render call), CPU seconds per frame, pose and BVH ms per frame (stats sidecars), noise (RMSE
# between the seeds / sqrt 2, RGB, median over frames) and the ratios to Cycles.
#   tests/bench/bench_anim.sh [BUILD_DIR] [REPS]     (report also in BUILD_DIR/bench-anim/report.md)
# Environment: FRAMES (1-24), SPP (16), THREADS (2), CYCLES (1; 0 skips the Cycles side).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${1:-$root/build}"; reps="${2:-1}"
frames="${FRAMES:-1-24}"; spp="${SPP:-16}"; threads="${THREADS:-2}"; cycles="${CYCLES:-1}"
. "$root/tests/bench/bench_common.sh"
out="$build/bench-anim"; rm -rf "$out"; mkdir -p "$out"
first=${frames%-*}; last=${frames#*-}
if [ "$cycles" = 1 ]; then
  if ! command -v blender >/dev/null || ! /usr/bin/python3 -c "import numpy" 2>/dev/null; then
    as_root=(); [ "$(id -u)" -eq 0 ] || as_root=(sudo -E)
    DEBIAN_FRONTEND=noninteractive "${as_root[@]}" apt-get install -y -qq --no-install-recommends blender python3-numpy
  fi
  glbs=()
  for ((f = first; f <= last; ++f)); do  # frame f is at f / 24 s of the animations (scene: track at 0)
    g=$(printf '%s/pose.%04d.glb' "$out" "$f")
    "$md3r" export sergei --legs LEGS_RUN --torso TORSO_STAND --time "$(awk -v f="$f" 'BEGIN {print f / 24}')" --out "$g" >/dev/null
    glbs+=("$g")
  done
fi

declare -A SEC CPU POSE BVH   # mode -> newline-separated samples
md3r_run() {  # mode seed extra-args...
  local mode=$1 seed=$2; shift 2
  "$md3r" render "$root/tests/bench/bench-anim.toml" --frames "$frames" --spp "$spp" --threads "$threads" --no-preview --no-report \
    --set render.seed="$seed" "$@" --out "$out/$mode.s$seed.####.exr" >"$out/$mode.s$seed.log" 2>&1
  local j=("$out/$mode.s$seed".*.exr.json)
  SEC[$mode]+=$(sidecar_field seconds "${j[@]}")$'\n'; CPU[$mode]+=$(sidecar_field cpu_seconds "${j[@]}")$'\n'
  POSE[$mode]+=$(sidecar_field pose_ms "${j[@]}")$'\n'; BVH[$mode]+=$(sidecar_field bvh_ms "${j[@]}")$'\n'
}
cycles_run() {  # seed
  SEC[cycles]+=$(CYCLES_GROUND_Z=0.000397 blender -b --factory-startup -t "$threads" --python-exit-code 1 \
    --python "$root/tests/bench/peer/cycles_anim.py" -- "$out/cycles.s$1" "$spp" "$1" "${glbs[@]}" 2>&1 |
    sed -n 's/^render_seconds //p')$'\n'
}
for r in $(seq "$reps"); do
  for seed in 1 2; do
    md3r_run noblur "$seed"
    md3r_run blur "$seed" --set 'camera.shutter=[-0.25,0.25]' --set camera.time_samples=3
    [ "$cycles" = 1 ] && cycles_run "$seed"
  done
done
noise() {  # mode -> median over frames of the seed noise
  for ((f = first; f <= last; ++f)); do
    seed_noise "$(printf '%s/%s.s1.%04d.exr' "$out" "$1" "$f")" "$(printf '%s/%s.s2.%04d.exr' "$out" "$1" "$f")"; echo
  done | median
}
med() { printf '%s' "$1" | grep -v '^$' | median; }
report="$out/report.md"
{
  echo "bench-anim: $(host_line)"
  echo "frames $frames of tests/bench/bench-anim.toml, ${spp} spp, $threads threads, $reps repetition(s) x 2 seeds; medians over frames and runs"
  echo
  echo "| renderer | deformation blur | s/frame | CPU s/frame | pose ms | BVH ms | pose+BVH of frame | noise | time vs Cycles | noise vs Cycles |"
  echo "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|"
} >"$report"
tc=$([ "$cycles" = 1 ] && med "${SEC[cycles]}" || echo nan); nc=$([ "$cycles" = 1 ] && noise cycles || echo nan)
for mode in noblur blur; do
  awk -v m="$mode" -v s="$(med "${SEC[$mode]}")" -v c="$(med "${CPU[$mode]}")" -v p="$(med "${POSE[$mode]}")" -v b="$(med "${BVH[$mode]}")" \
      -v n="$(noise "$mode")" -v tc="$tc" -v nc="$nc" 'BEGIN {
    printf "| md3render | %s | %.3f | %.3f | %.2f | %.2f | %.2f %% | %.5f | %s | %s |\n", m == "blur" ? "3 steps" : "none", s, c, p, b,
      (p + b) / 10 / s, n, tc == "nan" ? "-" : sprintf("%.2f", s / tc), nc == "nan" ? "-" : sprintf("%.2f", n / nc) }' >>"$report"
done
[ "$cycles" = 1 ] && awk -v s="$tc" -v n="$nc" 'BEGIN {printf "| Cycles | none (static pose per frame) | %.3f | - | - | - | - | %.5f | 1 | 1 |\n", s, n}' >>"$report"
cat "$report"
