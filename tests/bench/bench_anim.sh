#!/usr/bin/env bash
# tests/bench/bench_anim.sh — bench-anim (docs/performance.md, "The benchmark suite"): 24 frames of
# sergei running (tests/bench/bench-anim.toml: LEGS_RUN + TORSO_STAND, bench-still's setup) at
# 640x360, 16 spp, without and with 3-step deformation motion blur (shutter [-0.25, 0.25] frames),
# md3render against Cycles (tests/bench/peer/cycles_anim.py), two seeds each, REPS times, A/B
# interleaved. Both sides render the same triangles: per frame f, md3render's glTF exports at
# t = (f - 0.25, f, f + 0.25) / 24 s (the times md3render poses the MD3 at with time_samples = 3);
# Cycles' unblurred frame is the centre export, its blurred frame the same mesh with the three poses
# in a Mesh Cache (.pc2) and Cycles' deformation blur over 3 time steps, shutter 0.5 frames, centred.
# Prints medians over frames and repetitions, per blur mode against Cycles in the same mode: seconds
# per frame (md3render: the batch's frame wall time = pose + BVH + render + EXR; Cycles: the render
# call = sync + BVH + render), CPU seconds per frame, pose and BVH ms per frame (stats sidecars),
# noise (RMSE between the seeds / sqrt 2, RGB, median over frames), the time and noise ratios, and
# the time md3render needs for Cycles' noise (time ratio x noise ratio^2, noise ~ 1/sqrt(spp)).
#   tests/bench/bench_anim.sh [BUILD_DIR] [REPS]     (report also in BUILD_DIR/bench-anim/report.md)
# Environment: FRAMES (1-24), SPP (16), THREADS (2), CYCLES (1; 0 skips the Cycles side).
#   CHECK=1: instead of the benchmark, the geometry check (BUILD_DIR/bench-anim-check/check.md):
#   frame CHECK_FRAME (14, the largest shutter motion: 0.17 m) at CHECK_RES (320x180) and CHECK_SPP (256), both renderers, without and
#   with blur; compares image means, means per region (a 4x4 grid of tiles) and, where the legs
#   move, how much each renderer's blurred image differs from its unblurred one and from the other
#   renderer's blurred image (bench_anim_check.py). Exits 1 if Cycles does not blur there.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${1:-$root/build}"; reps="${2:-1}"
frames="${FRAMES:-1-24}"; spp="${SPP:-16}"; threads="${THREADS:-2}"; cycles="${CYCLES:-1}"
check="${CHECK:-0}"; res=640x360
if [ "$check" = 1 ]; then
  frames="${CHECK_FRAME:-14}-${CHECK_FRAME:-14}"; spp="${CHECK_SPP:-256}"; res="${CHECK_RES:-320x180}"; cycles=1; reps=1
fi
. "$root/tests/bench/bench_common.sh"
out="$build/bench-anim"; [ "$check" = 1 ] && out="$build/bench-anim-check"
rm -rf "$out"; mkdir -p "$out/pc2"
first=${frames%-*}; last=${frames#*-}
blur_args=(--set 'camera.shutter=[-0.25,0.25]' --set camera.time_samples=3)
if [ "$cycles" = 1 ]; then
  if ! command -v blender >/dev/null || ! /usr/bin/python3 -c "import numpy" 2>/dev/null; then
    as_root=(); [ "$(id -u)" -eq 0 ] || as_root=(sudo -E)
    DEBIAN_FRONTEND=noninteractive "${as_root[@]}" apt-get install -y -qq --no-install-recommends blender python3-numpy
  fi
  centres=(); triples=()
  for ((f = first; f <= last; ++f)); do  # frame f is at f / 24 s of the animations (scene: track at 0)
    for k in 0 1 2; do
      g=$(printf '%s/pose.%04d.%d.glb' "$out" "$f" "$k")
      "$md3r" export sergei --legs LEGS_RUN --torso TORSO_STAND --out "$g" \
        --time "$(awk -v f="$f" -v k="$k" 'BEGIN {printf "%.9g", (f + (k - 1) * 0.25) / 24}')" >/dev/null
      triples+=("$g"); [ "$k" = 1 ] && centres+=("$g")
    done
  done
  # One Blender process imports all exports, checks that they share objects, vertex counts and
  # face-vertex lists, and writes each frame's 3 poses as .pc2 caches.
  blender -b --factory-startup -t "$threads" --python-exit-code 1 --python "$root/tests/bench/peer/cycles_anim.py" -- \
    prepare "$out/pc2/shutter" "$first" "${triples[@]}" >"$out/cycles.prepare.log" 2>&1 ||
    { tail -20 "$out/cycles.prepare.log" >&2; echo "bench_anim.sh: preparing the Cycles shutter caches failed" >&2; exit 1; }
  grep '^prepared frame' "$out/cycles.prepare.log" | head -1
fi

declare -A SEC CPU POSE BVH   # mode -> newline-separated samples
md3r_run() {  # mode seed extra-args...
  local mode=$1 seed=$2; shift 2
  "$md3r" render "$root/tests/bench/bench-anim.toml" --frames "$frames" --spp "$spp" --threads "$threads" --no-preview --no-report \
    --set render.seed="$seed" --set "render.resolution=[${res%x*},${res#*x}]" "$@" \
    --out "$out/$mode.s$seed.####.exr" >"$out/$mode.s$seed.log" 2>&1 ||
    { tail -20 "$out/$mode.s$seed.log" >&2; echo "bench_anim.sh: md3render $mode seed $seed failed" >&2; exit 1; }
  local j=("$out/$mode.s$seed".*.exr.json)
  SEC[$mode]+=$(sidecar_field seconds "${j[@]}")$'\n'; CPU[$mode]+=$(sidecar_field cpu_seconds "${j[@]}")$'\n'
  POSE[$mode]+=$(sidecar_field pose_ms "${j[@]}")$'\n'; BVH[$mode]+=$(sidecar_field bvh_ms "${j[@]}")$'\n'
}
cycles_run() {  # mode (cnoblur | cblur) seed
  local mode=$1 seed=$2 blur=none log="$out/$1.s$2.log"
  [ "$mode" = cblur ] && blur=blur
  CYCLES_GROUND_Z=0.000397 CYCLES_RES="$res" blender -b --factory-startup -t "$threads" --python-exit-code 1 \
    --python "$root/tests/bench/peer/cycles_anim.py" -- render "$out/$mode.s$seed" "$spp" "$seed" "$blur" "$first" \
    "$out/pc2/shutter" "${centres[@]}" >"$log" 2>&1 ||
    { tail -20 "$log" >&2; echo "bench_anim.sh: Cycles $mode seed $seed failed" >&2; exit 1; }
  grep '^shutter cache check' "$log" || true
  SEC[$mode]+=$(sed -n 's/^render_seconds //p' "$log")$'\n'
}
for r in $(seq "$reps"); do
  for seed in 1 2; do
    [ "$check" = 1 ] && [ "$seed" = 2 ] && continue
    echo "rep $r seed $seed: $(uptime)"
    md3r_run noblur "$seed"
    [ "$cycles" = 1 ] && cycles_run cnoblur "$seed"
    md3r_run blur "$seed" "${blur_args[@]}"
    [ "$cycles" = 1 ] && cycles_run cblur "$seed"
  done
done
echo "end: $(uptime)"

if [ "$check" = 1 ]; then
  f=$(printf '%04d' "$first")
  for m in noblur blur cnoblur cblur; do oiiotool "$out/$m.s1.$f.exr" --ch R,G,B -d float --eraseattrib ".*" -o "$out/$m.fits"; done
  {
    echo "bench-anim geometry check: $(host_line)"
    echo "frame $first of tests/bench/bench-anim.toml at $res, $spp spp, seed 1, md3render and Cycles, without and with 3-step deformation blur"
    echo
  } >"$out/check.md"
  rc=0
  /usr/bin/python3 "$root/tests/bench/bench_anim_check.py" "$out"/noblur.fits "$out"/blur.fits "$out"/cnoblur.fits "$out"/cblur.fits \
    >>"$out/check.md" || rc=$?
  cat "$out/check.md"
  exit "$rc"
fi

noise() {  # mode -> median over frames of the seed noise
  for ((f = first; f <= last; ++f)); do
    seed_noise "$(printf '%s/%s.s1.%04d.exr' "$out" "$1" "$f")" "$(printf '%s/%s.s2.%04d.exr' "$out" "$1" "$f")"; echo
  done | median
}
med() { printf '%s' "$1" | grep -v '^$' | median; }
report="$out/report.md"
{
  echo "bench-anim: $(host_line)"
  echo "frames $frames of tests/bench/bench-anim.toml, ${spp} spp, $threads threads, $reps repetition(s) x 2 seeds; medians over frames and runs;"
  echo "ratios against Cycles in the same blur mode; time to Cycles' noise = time ratio x noise ratio^2"
  echo
  echo "| renderer | deformation blur | s/frame | CPU s/frame | pose ms | BVH ms | pose+BVH of frame | noise | time vs Cycles | noise vs Cycles | time to Cycles' noise |"
  echo "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
} >"$report"
for mode in noblur blur; do
  cmode=c$mode
  tc=$([ "$cycles" = 1 ] && med "${SEC[$cmode]}" || echo nan); nc=$([ "$cycles" = 1 ] && noise "$cmode" || echo nan)
  awk -v m="$mode" -v s="$(med "${SEC[$mode]}")" -v c="$(med "${CPU[$mode]}")" -v p="$(med "${POSE[$mode]}")" -v b="$(med "${BVH[$mode]}")" \
      -v n="$(noise "$mode")" -v tc="$tc" -v nc="$nc" 'BEGIN {
    printf "| md3render | %s | %.3f | %.3f | %.2f | %.2f | %.2f %% | %.5f | %s | %s | %s |\n", m == "blur" ? "3 steps" : "none", s, c, p, b,
      (p + b) / 10 / s, n, tc == "nan" ? "-" : sprintf("%.2f", s / tc), nc == "nan" ? "-" : sprintf("%.2f", n / nc),
      (tc == "nan" || nc == "nan") ? "-" : sprintf("%.2f", s / tc * (n / nc) ^ 2) }' >>"$report"
  [ "$cycles" = 1 ] && awk -v m="$mode" -v s="$tc" -v n="$nc" 'BEGIN {
    printf "| Cycles | %s | %.3f | - | - | - | - | %.5f | 1 | 1 | 1 |\n", m == "blur" ? "3 steps" : "none", s, n}' >>"$report"
done
cat "$report"
