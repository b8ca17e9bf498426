#!/usr/bin/env bash
# tests/bench/bench_peer.sh — bench-still side by side with Cycles (docs/performance.md), in one run:
# md3render renders scenes/bench-still.toml, Cycles renders the same triangles from md3render's own
# glTF export (tests/bench/peer/cycles_still.py), A/B interleaved, at each spp with two seeds, REPS
# times. Prints median render times, image means, noise (RMSE between the two seeds' renders / sqrt 2,
# RGB) and the ratios, and md3render's time to reach Cycles' 64-spp noise (noise ~ 1/sqrt(spp)).
# Installs Blender (and the numpy its glTF importer needs) from Debian when missing.
#   tests/bench/bench_peer.sh [BUILD_DIR] [REPS]        (results also in BUILD_DIR/bench-peer/report.md)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${1:-$root/build}"; reps="${2:-3}"
md3r="$build/renderer/cli/md3render"
out="$build/bench-peer"; mkdir -p "$out"
[ -x "$md3r" ] || { echo "bench_peer: build md3render first (scripts/build.sh)" >&2; exit 1; }
if ! command -v blender >/dev/null || ! /usr/bin/python3 -c "import numpy" 2>/dev/null; then
  as_root=(); [ "$(id -u)" -eq 0 ] || as_root=(sudo -E)
  DEBIAN_FRONTEND=noninteractive "${as_root[@]}" apt-get install -y -qq --no-install-recommends blender python3-numpy
fi
"$md3r" export sergei --legs BOTH_DEATH1 --torso BOTH_DEATH1 --time 0 --out "$out/bench.glb" >/dev/null

secs_md3r() {  # spp seed -> render seconds (the frame's render time, as Cycles' is its render call)
  "$md3r" render "$root/scenes/bench-still.toml" --spp "$1" --no-preview --set render.seed="$2" \
    --out "$out/md3r_$1_$2.####.exr" 2>&1 | sed -n 's/.* end \([0-9.]*\) s .*/\1/p' | tail -1
}
secs_cycles() {
  blender -b --factory-startup -t 2 --python-exit-code 1 --python "$root/tests/bench/peer/cycles_still.py" -- \
    "$out/bench.glb" "$out/cycles_$1_$2.exr" "$1" "$2" 2>&1 | sed -n 's/^render_seconds //p'
}
median() { sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2}'; }
rms() { oiiotool "$1" --ch R,G,B "$2" --ch R,G,B --diff 2>&1 | sed -n 's/.*RMS error = \([0-9.e+-]*\).*/\1/p'; }
mean() { oiiotool "$1" --ch R,G,B --printstats 2>&1 | sed -n 's/.*Stats Avg: \([0-9.]*\) \([0-9.]*\) \([0-9.]*\).*/\1 \2 \3/p' |
         awk '{printf "%.5f", ($1 + $2 + $3) / 3}'; }

report="$out/report.md"
{
  echo "bench-still, $(date -u +%Y-%m-%d), $(nproc) cores, $reps repetitions per renderer and spp (medians)"
  echo
  echo "| spp | md3render s | Cycles s | time ratio | md3render noise | Cycles noise | noise ratio | md3render mean | Cycles mean |"
  echo "|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
} > "$report"
declare -A T N
for spp in 16 64; do
  tm=(); tc=()
  for r in $(seq "$reps"); do
    for seed in 1 2; do
      tm+=("$(secs_md3r "$spp" "$seed")"); tc+=("$(secs_cycles "$spp" "$seed")")
    done
  done
  T[m$spp]=$(printf '%s\n' "${tm[@]}" | median); T[c$spp]=$(printf '%s\n' "${tc[@]}" | median)
  N[m$spp]=$(awk -v e="$(rms "$out/md3r_${spp}_1.0001.exr" "$out/md3r_${spp}_2.0001.exr")" 'BEGIN {printf "%.5f", e / sqrt(2)}')
  N[c$spp]=$(awk -v e="$(rms "$out/cycles_${spp}_1.exr" "$out/cycles_${spp}_2.exr")" 'BEGIN {printf "%.5f", e / sqrt(2)}')
  awk -v s="$spp" -v a="${T[m$spp]}" -v b="${T[c$spp]}" -v na="${N[m$spp]}" -v nb="${N[c$spp]}" \
      -v ma="$(mean "$out/md3r_${spp}_1.0001.exr")" -v mb="$(mean "$out/cycles_${spp}_1.exr")" \
      'BEGIN {printf "| %d | %.3f | %.3f | %.2f | %.5f | %.5f | %.2f | %s | %s |\n", s, a, b, a / b, na, nb, na / nb, ma, mb}' >> "$report"
done
# md3render's time to Cycles' 64-spp noise: spp_needed = 64 (N_m64 / N_c64)^2, time linear in spp.
awk -v t="${T[m64]}" -v nm="${N[m64]}" -v nc="${N[c64]}" -v tc="${T[c64]}" 'BEGIN {
  spp = 64 * (nm / nc) ^ 2; tt = t * spp / 64;
  printf "\nmd3render reaches Cycles 64-spp noise (%.5f) at ~%.0f spp in ~%.2f s = %.2f x Cycles 64-spp time (%.2f s)\n", nc, spp, tt, tt / tc, tc }' >> "$report"
cat "$report"
