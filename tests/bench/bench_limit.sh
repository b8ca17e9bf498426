#!/usr/bin/env bash
# tests/bench/bench_limit.sh — bench-limit (docs/performance.md, "The benchmark suite"): md3render's
# ray rate on one bench-still frame (scenes/bench-still.toml, RES / SPP below, 1 thread) against a
# bare Embree loop tracing the very same rays on the very same triangles: md3render renders the frame
# REPS times (Mrays/s from its stats sidecar: closest-hit + shadow queries / render seconds), then once
# more with MD3R_RECORD_RAYS (renderer/accel/ray_recorder.h), and bench_limit replays that recording
# (1-ray, 4/8/16-wide packets and 1M streams, without a filter and with back-face culling). Prints the
# fraction of the bare rate md3render reaches, and (PERF=1) a perf profile of the frame by DSO and symbol.
#   tests/bench/bench_limit.sh [BUILD_DIR] [REPS]     (report also in BUILD_DIR/bench-limit/report.md)
# Environment: RES (320x180), SPP (4), PERF (1; 0 skips the profile), PERF_RES (640x360), PERF_SPP (16);
# SCENE (scenes/bench-still.toml) and FRAME (its first) measure another shot, SET more --set key=value
# pairs, space-separated (e.g. SCENE=tests/bench/bench-anim.toml FRAME=12
# SET='camera.shutter=[-0.25,0.25] camera.time_samples=3' for bench-anim with deformation blur).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${1:-$root/build}"; reps="${2:-3}"
res="${RES:-320x180}"; spp="${SPP:-4}"; perf="${PERF:-1}"; perf_res="${PERF_RES:-640x360}"; perf_spp="${PERF_SPP:-16}"
scene="${SCENE:-$root/scenes/bench-still.toml}"; frame_no="${FRAME:-}"
extra=(); for kv in ${SET:-}; do extra+=(--set "$kv"); done
[ -n "$frame_no" ] && extra+=(--frames "$frame_no")
. "$root/tests/bench/bench_common.sh"
limit="$build/tests/bench/bench_limit"
[ -x "$limit" ] || { echo "bench_limit: build the bench_limit target first" >&2; exit 1; }
out="$build/bench-limit"; rm -rf "$out"; mkdir -p "$out"
frame() {  # -> its sidecar
  "$md3r" render "$scene" --res "$res" --spp "$spp" --threads 1 --no-preview --no-report \
    --set render.seed=1 "${extra[@]}" --out "$out/f.####.exr" >"$out/render.log" 2>&1
  ls "$out"/f.*.exr.json | head -1
}
rates=()
for r in $(seq "$reps"); do rates+=("$(sidecar_field mrays_per_s "$(frame)")"); done
m_rate=$(printf '%s\n' "${rates[@]}" | median)
m_rays=$(sidecar_field rays "$(ls "$out"/f.*.exr.json | head -1)")
MD3R_RECORD_RAYS="$out/rays.bin" frame >/dev/null
"$limit" "$out/rays.bin" --reps 5 >"$out/bare.md"
"$limit" "$out/rays.bin" --reps 5 --cull >"$out/cull.md"
report="$out/report.md"
{
  echo "bench-limit: $(host_line)"
  echo "${scene#$root/} ${frame_no:+frame $frame_no }${SET:+($SET) }at $res, $spp spp, seed 1, 1 thread; md3render: median of $reps renders, $m_rays rays per frame"
  echo
  echo "md3render: **$m_rate Mrays/s** (the whole frame: camera rays, shading, sampling, film, per closest-hit + shadow query)"
  echo
  for f in bare cull; do
    echo "$(head -1 "$out/$f.md")"
    echo
    tail -n +2 "$out/$f.md" | awk -v m="$m_rate" -F'|' '!/^\|/ {print ""; print; next} NR == 1 {print $0 " md3render / this |"; next}
      NR == 2 {print $0 "---:|"; next} {printf "%s %.3f |\n", $0, m / $3}'
    echo
  done
} >"$report"
if [ "$perf" = 1 ]; then
  apt_need perf linux-perf
  perf record -q -F 999 -o "$out/perf.data" -- "$md3r" render "$scene" --res "$perf_res" --spp "$perf_spp" \
    --threads 1 --no-preview --no-report --set render.seed=1 "${extra[@]}" --out "$out/p.####.exr" >/dev/null 2>&1
  perf report -i "$out/perf.data" --stdio --no-children --sort dso --percent-limit 0.5 2>/dev/null | grep -v '^#' | grep -v '^$' |
    tr -s ' ' >"$out/perf-dso.txt" || true
  perf report -i "$out/perf.data" --stdio --no-children --sort dso,symbol --percent-limit 0.7 2>/dev/null | grep -v '^#' | grep -v '^$' |
    tr -s ' ' | sed 's/ - *- *$//' | cut -c1-140 >"$out/perf-symbols.txt" || true
  { echo "perf profile of ${scene#$root/} at $perf_res, $perf_spp spp, 1 thread (the whole process), by DSO:"; echo; echo '```'; cat "$out/perf-dso.txt"; echo '```'
    echo; echo "top symbols:"; echo; echo '```'; cat "$out/perf-symbols.txt"; echo '```'; } >>"$report"
fi
cat "$report"
