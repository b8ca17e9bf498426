#!/usr/bin/env bash
# tests/bench/bench_crowd.sh — bench-crowd (docs/performance.md, "The benchmark suite"): 1, 4, 16
# and 64 OpenArena characters on a centred grid (the scene generator of
# tests/farm/crowd_memory_test.sh: four models, weapons, each character with its own legs animation
# and phase, 3 time samples over the shutter [-0.25, 0.25]), 640x360, 16 spp, a few frames, REPS
# times. Prints medians: seconds per frame (wall, pose + BVH + render + EXR), CPU s per frame, pose
# and BVH ms per frame and their share of the frame (stats sidecars), peak RSS (/usr/bin/time -v)
# and the ratios to one character.
#   tests/bench/bench_crowd.sh [BUILD_DIR] [REPS]     (report also in BUILD_DIR/bench-crowd/report.md)
# Environment: COUNTS ("1 4 16 64"), FRAMES (1-4), SPP (16), RES (640x360), THREADS (2), STEPS (3).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${1:-$root/build}"; reps="${2:-1}"
counts="${COUNTS:-1 4 16 64}"; frames="${FRAMES:-1-4}"; spp="${SPP:-16}"; res="${RES:-640x360}"
threads="${THREADS:-2}"; steps="${STEPS:-3}"
. "$root/tests/bench/bench_common.sh"
[ -x /usr/bin/time ] || apt_need /usr/bin/time time
out="$build/bench-crowd"; rm -rf "$out"; mkdir -p "$out"

crowd_scene() {  # N -> scene on stdout: an s x s grid (s = sqrt N), 2 m apart, the camera backing off with s
  local n=$1 s; s=$(awk -v n="$1" 'BEGIN {print int(sqrt(n) + 0.5)}')
  printf '[render]\nresolution = [640, 360]\nspp = 16\nmax_depth = 5\n\n[frames]\nrange = "1-24"\nfps = 24\n\n'
  printf '[camera]\nposition = [0.0, %s, %s]\nlook_at = [0.0, 0.5, 0.0]\nfov = 50\n' \
    "$(awk -v s="$s" 'BEGIN {print 1 + s}')" "$(awk -v s="$s" 'BEGIN {print 3 + 1.6 * s}')"
  if [ "$steps" -gt 1 ]; then printf 'shutter = [-0.25, 0.25]\ntime_samples = %d\n\n' "$steps"; else printf 'shutter = [0.0, 0.0]\ntime_samples = 1\n\n'; fi
  printf '[[light]]\ntype = "environment"\ncolor = [0.5, 0.5, 0.5]\n\n[ground]\n\n'
  local models=(sergei sarge kyonshi major) weapons=(machinegun rocketl shotgun "") anims=(LEGS_RUN LEGS_WALK LEGS_IDLE LEGS_BACK)
  for ((i = 0; i < n; ++i)); do
    printf '[[character]]\nname = "c%d"\nmodel = "%s"\nposition = [%s, 0.0, %s]\nyaw = %d\n' $i "${models[i % 4]}" \
      "$(awk -v i=$i -v s="$s" 'BEGIN {printf "%.1f", (i % s) * 2 - (s - 1)}')" \
      "$(awk -v i=$i -v s="$s" 'BEGIN {printf "%.1f", int(i / s) * 2 - (s - 1)}')" $(( i * 37 % 360 ))
    [ -n "${weapons[(i / 4) % 4]}" ] && printf 'weapon = "%s"\n' "${weapons[(i / 4) % 4]}"
    printf '  [[character.track]]\n  at = %s\n  legs = "%s"\n  torso = "TORSO_STAND"\n\n' "0.0$((i % 10))" "${anims[(i / 2) % 4]}"
  done
}

declare -A SEC CPU POSE BVH RSS TRI
for n in $counts; do crowd_scene "$n" >"$out/crowd$n.toml"; done
for r in $(seq "$reps"); do
  for n in $counts; do  # interleaved: every count once per repetition
    /usr/bin/time -v "$md3r" render "$out/crowd$n.toml" --frames "$frames" --spp "$spp" --res "$res" --threads "$threads" \
      --no-preview --no-report --out "$out/c$n.####.exr" >"$out/c$n.log" 2>&1
    j=("$out/c$n".*.exr.json)
    SEC[$n]+=$(sidecar_field seconds "${j[@]}")$'\n'; CPU[$n]+=$(sidecar_field cpu_seconds "${j[@]}")$'\n'
    POSE[$n]+=$(sidecar_field pose_ms "${j[@]}")$'\n'; BVH[$n]+=$(sidecar_field bvh_ms "${j[@]}")$'\n'
    RSS[$n]+=$(sed -n 's/.*Maximum resident set size (kbytes): \([0-9]*\).*/\1/p' "$out/c$n.log")$'\n'
  done
done
med() { printf '%s' "$1" | grep -v '^$' | median; }
report="$out/report.md"
{
  echo "bench-crowd: $(host_line)"
  echo "frames $frames, $res, $spp spp, $steps time step(s), $threads threads, $reps repetition(s); medians over frames and runs"
  echo
  echo "| characters | s/frame | CPU s/frame | pose ms | BVH ms | pose+BVH of frame | peak RSS MB | time vs 1 | pose+BVH vs 1 |"
  echo "|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
} >"$report"
one=$(echo "$counts" | awk '{print $1}')
s1=$(med "${SEC[$one]}"); pb1=$(awk -v p="$(med "${POSE[$one]}")" -v b="$(med "${BVH[$one]}")" 'BEGIN {print p + b}')
for n in $counts; do
  awk -v n="$n" -v s="$(med "${SEC[$n]}")" -v c="$(med "${CPU[$n]}")" -v p="$(med "${POSE[$n]}")" -v b="$(med "${BVH[$n]}")" \
      -v m="$(med "${RSS[$n]}")" -v s1="$s1" -v pb1="$pb1" 'BEGIN {
    printf "| %d | %.3f | %.3f | %.2f | %.2f | %.2f %% | %.0f | %.2f | %.1f |\n", n, s, c, p, b, (p + b) / 10 / s, m / 1024, s / s1, (p + b) / pb1 }' >>"$report"
done
cat "$report"
