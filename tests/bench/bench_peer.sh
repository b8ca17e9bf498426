#!/usr/bin/env bash
# tests/bench/bench_peer.sh — bench-still side by side with Cycles (docs/performance.md), in one run:
# md3render renders scenes/bench-still.toml, Cycles renders the same triangles from md3render's own
# glTF export (tests/bench/peer/cycles_still.py), A/B interleaved, at each spp with two seeds, REPS
# times. Prints median render times, image means, noise (RMSE between the two seeds' renders / sqrt 2,
# RGB; and RMSE against each renderer's own high-spp reference) and the ratios; md3render's time to
# reach Cycles' 64-spp noise, and the noise and time of Cycles with its adaptive sampling on
# (threshold 0.01) with md3render's time to reach that noise (noise ~ 1/sqrt(spp)).
# Installs Blender (and the numpy its glTF importer needs) from Debian when missing.
#   tests/bench/bench_peer.sh [BUILD_DIR] [REPS]        (results also in BUILD_DIR/bench-peer/report.md)
# Environment: SPPS (default "16 64 256"), REF_SPP (default 1024; 0 skips the references).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${1:-$root/build}"; reps="${2:-3}"
spps="${SPPS:-16 64 256}"; ref_spp="${REF_SPP:-1024}"
md3r="$build/renderer/cli/md3render"
out="$build/bench-peer"; mkdir -p "$out"
[ -x "$md3r" ] || { echo "bench_peer: build md3render first (scripts/build.sh)" >&2; exit 1; }
if ! command -v blender >/dev/null || ! /usr/bin/python3 -c "import numpy" 2>/dev/null; then
  as_root=(); [ "$(id -u)" -eq 0 ] || as_root=(sudo -E)
  DEBIAN_FRONTEND=noninteractive "${as_root[@]}" apt-get install -y -qq --no-install-recommends blender python3-numpy
fi
"$md3r" export sergei --legs BOTH_DEATH1 --torso BOTH_DEATH1 --time 0 --out "$out/bench.glb" >/dev/null

secs_md3r() {  # spp seed [name] -> render seconds (the frame's render time, as Cycles' is its render call)
  "$md3r" render "$root/scenes/bench-still.toml" --spp "$1" --no-preview --set render.seed="$2" \
    --out "$out/${3:-md3r_$1_$2}.####.exr" 2>&1 | sed -n 's/.* end \([0-9.]*\) s .*/\1/p' | tail -1
}
secs_cycles() {  # spp seed [adaptive] [name]
  blender -b --factory-startup -t 2 --python-exit-code 1 --python "$root/tests/bench/peer/cycles_still.py" -- \
    "$out/bench.glb" "$out/${4:-cycles_$1_$2}.exr" "$1" "$2" ${3:-} 2>&1 | sed -n 's/^render_seconds //p'
}
median() { sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2}'; }
rms() { oiiotool "$1" --ch R,G,B "$2" --ch R,G,B --diff 2>&1 | sed -n 's/.*RMS error = \([0-9.e+-]*\).*/\1/p'; }
seed_noise() { awk -v e="$(rms "$1" "$2")" 'BEGIN {printf "%.5f", e / sqrt(2)}'; }
mean() { oiiotool "$1" --ch R,G,B --printstats 2>&1 | sed -n 's/.*Stats Avg: \([0-9.]*\) \([0-9.]*\) \([0-9.]*\).*/\1 \2 \3/p' |
         awk '{printf "%.5f", ($1 + $2 + $3) / 3}'; }

if [ "$ref_spp" -gt 0 ]; then  # each renderer's own converged image (seed 99), for RMSE against a reference
  secs_md3r "$ref_spp" 99 md3r_ref >/dev/null
  secs_cycles "$ref_spp" 99 "" cycles_ref >/dev/null
fi
ref_rmse() { [ "$ref_spp" -gt 0 ] && printf "%.5f" "$(rms "$1" "$2")" || echo "-"; }

report="$out/report.md"
{
  echo "bench-still, $(date -u +%Y-%m-%d), $(nproc) cores, $reps repetitions per renderer and spp (medians)"
  echo
  echo "| spp | md3render s | Cycles s | time ratio | md3render noise | Cycles noise | noise ratio | md3render RMSE vs ref | Cycles RMSE vs ref | md3render mean | Cycles mean |"
  echo "|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
} > "$report"
declare -A T N
for spp in $spps; do
  tm=(); tc=()
  for r in $(seq "$reps"); do
    for seed in 1 2; do
      tm+=("$(secs_md3r "$spp" "$seed")"); tc+=("$(secs_cycles "$spp" "$seed")")
    done
  done
  T[m$spp]=$(printf '%s\n' "${tm[@]}" | median); T[c$spp]=$(printf '%s\n' "${tc[@]}" | median)
  N[m$spp]=$(seed_noise "$out/md3r_${spp}_1.0001.exr" "$out/md3r_${spp}_2.0001.exr")
  N[c$spp]=$(seed_noise "$out/cycles_${spp}_1.exr" "$out/cycles_${spp}_2.exr")
  awk -v s="$spp" -v a="${T[m$spp]}" -v b="${T[c$spp]}" -v na="${N[m$spp]}" -v nb="${N[c$spp]}" \
      -v ra="$(ref_rmse "$out/md3r_${spp}_1.0001.exr" "$out/md3r_ref.0001.exr")" \
      -v rb="$(ref_rmse "$out/cycles_${spp}_1.exr" "$out/cycles_ref.exr")" \
      -v ma="$(mean "$out/md3r_${spp}_1.0001.exr")" -v mb="$(mean "$out/cycles_${spp}_1.exr")" \
      'BEGIN {printf "| %d | %.3f | %.3f | %.2f | %.5f | %.5f | %.2f | %s | %s | %s | %s |\n", s, a, b, a / b, na, nb, na / nb, ra, rb, ma, mb}' >> "$report"
done
# md3render's time to a target noise: spp_needed = 64 (N_m64 / target)^2, time linear in spp.
to_noise() {  # target_noise peer_seconds label
  awk -v t="${T[m64]}" -v nm="${N[m64]}" -v nc="$1" -v tc="$2" -v what="$3" 'BEGIN {
    spp = 64 * (nm / nc) ^ 2; tt = t * spp / 64;
    printf "md3render reaches %s (%.5f) at ~%.0f spp in ~%.2f s = %.2f x that run'"'"'s time (%.2f s)\n", what, nc, spp, tt, tt / tc, tc }'
}
echo >> "$report"
to_noise "${N[c64]}" "${T[c64]}" "Cycles 64-spp noise" >> "$report"
# Cycles at its best: adaptive sampling (threshold 0.01, up to 1024 spp), two seeds, REPS times.
ta=()
for r in $(seq "$reps"); do
  for seed in 1 2; do ta+=("$(secs_cycles 1024 "$seed" adaptive "cycles_adaptive_$seed")"); done
done
t_adaptive=$(printf '%s\n' "${ta[@]}" | median)
n_adaptive=$(seed_noise "$out/cycles_adaptive_1.exr" "$out/cycles_adaptive_2.exr")
to_noise "$n_adaptive" "$t_adaptive" "Cycles adaptive (threshold 0.01) noise" >> "$report"
cat "$report"
