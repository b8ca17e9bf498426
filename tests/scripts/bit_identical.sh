#!/usr/bin/env bash
# tests/scripts/bit_identical.sh — "no behaviour change" check between two md3render binaries:
#   bit_identical.sh BASE_BINARY NEW_BINARY [WORK_DIR]
# Renders every scene of scenes/ small (every frame, plus a few --set variants that reach the
# spinning turntable, Cryptomatte, the denoiser, the shadow catcher and adaptive sampling), a few
# `preview` images and `export` glTF files with both binaries, then compares: EXR pixels and channel
# names exactly (headers carry render times, so not the files), PNG previews and .glb files byte for
# byte. Exit 0 when everything is identical, 1 at any difference (each one is listed), 2 on usage.
# Needs the OpenArena data (the scenes' default asset path or $MD3R_BASE) and oiiotool; with
# EXR_COMPARE=<build>/tests/farm/exr_compare it compares EXRs with that faster tool instead.
set -uo pipefail
if [ $# -lt 2 ]; then
  echo "usage: $0 BASE_BINARY NEW_BINARY [WORK_DIR]" >&2
  exit 2
fi
base="$(realpath "$1")"; new="$(realpath "$2")"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
work="${3:-$(mktemp -d /tmp/bit_identical.XXXXXX)}"
mkdir -p "$work"
RES="${BIT_RES:-48x27}"; SPP="${BIT_SPP:-2}"
fail=0

# Runs one command line (after the binary) with both binaries, outputs under $work/{base,new}/.
run_both() {
  local name="$1"; shift
  for side in base new; do
    local bin="$base"; [ "$side" = new ] && bin="$new"
    local out="$work/$side"
    mkdir -p "$out/$name"
    # Each side renders its own copy of the scenes (output paths are relative to the scene).
    if ! (cd "$out" && "$bin" "${@//@OUT@/$out/$name}" > "$out/$name.log" 2>&1); then
      echo "FAIL $name: $side binary failed (see $out/$name.log)"; fail=1
    fi
  done
}

compare_exr() {
  if [ -n "${EXR_COMPARE:-}" ]; then
    "$EXR_COMPARE" "$1" "$2" > /dev/null
  else
    [ "$(oiiotool --info -v "$1" | grep -i 'channel list')" = "$(oiiotool --info -v "$2" | grep -i 'channel list')" ] &&
      oiiotool "$1" "$2" --fail 0 --failpercent 0 --diff > /dev/null 2>&1
  fi
}

for side in base new; do
  rm -rf "$work/$side"; mkdir -p "$work/$side"
  cp -r "$root/scenes" "$work/$side/scenes"
  bin="$base"; [ "$side" = new ] && bin="$new"
  "$bin" make-prop crate "$work/$side/scenes/props/crate.glb" > /dev/null 2>&1 ||
    { echo "FAIL make-prop with the $side binary"; fail=1; }
done

small=(--res "$RES" --spp "$SPP" --no-report)
for scene in "$root"/scenes/*.toml; do
  s="$(basename "$scene" .toml)"
  run_both "$s" render "scenes/$s.toml" "${small[@]}" --out "@OUT@/$s.####.exr"
done
run_both turntable-spin render scenes/turntable.toml "${small[@]}" --frames 1-48x7 \
  --set 'camera.turntable.spin="character"' --out "@OUT@/spin.####.exr"
run_both duel-crypto render scenes/duel.toml "${small[@]}" --frames 1,13,24 \
  --set render.cryptomatte=true --out "@OUT@/crypto.####.exr"
run_both duel-denoise render scenes/duel.toml "${small[@]}" --frames 5 --denoise --out "@OUT@/dn.####.exr"
run_both still-catcher render scenes/bench-still.toml "${small[@]}" \
  --set ground.shadow_catcher=true --out "@OUT@/catcher.####.exr"
run_both still-adaptive render scenes/motion-blur-still.toml --res "$RES" --spp 32 --no-report \
  --set render.adaptive=true --set render.sampler='"independent"' --out "@OUT@/adaptive.####.exr"
run_both preview-idle preview sergei --res 40x30 --spp 4 --out "@OUT@/p.exr"
run_both preview-run preview sergei/blue --weapon bfg --legs LEGS_RUN --torso TORSO_ATTACK --time 0.37 \
  --res 40x30 --spp 4 --exposure 0.5 --out "@OUT@/p.exr"
run_both preview-lod preview major --lod 1 --legs BOTH_DEATH1 --torso BOTH_DEATH1 --time 2 --res 32x32 --spp 2 --out "@OUT@/p.exr"
run_both export-idle export sergei --out "@OUT@/e.glb"
run_both export-run export major --weapon grapple --legs LEGS_RUN --torso TORSO_GESTURE --time 0.61 --out "@OUT@/e.glb"

checked=0
while IFS= read -r -d '' f; do
  rel="${f#"$work/base/"}"
  other="$work/new/$rel"
  checked=$((checked + 1))
  if [ ! -f "$other" ]; then echo "FAIL $rel: missing from the new binary's outputs"; fail=1; continue; fi
  case "$f" in
    *.exr) compare_exr "$f" "$other" || { echo "FAIL $rel: EXR pixels or channels differ"; fail=1; } ;;
    *) cmp -s "$f" "$other" || { echo "FAIL $rel: bytes differ"; fail=1; } ;;
  esac
done < <(find "$work/base" -type f \( -name '*.exr' -o -name '*.png' -o -name '*.glb' \) -not -path '*/scenes/out/*' -print0 | sort -z)
extra=$(cd "$work/new" && find . -type f \( -name '*.exr' -o -name '*.png' -o -name '*.glb' \) | while read -r f; do [ -f "$work/base/$f" ] || echo "$f"; done)
[ -n "$extra" ] && { echo "FAIL only the new binary wrote: $extra"; fail=1; }
if [ "$checked" -eq 0 ]; then echo "FAIL nothing was rendered"; exit 1; fi
[ "$fail" -eq 0 ] && echo "bit-identical: $checked files (EXR pixels, PNG and glb bytes) in $work"
exit "$fail"
