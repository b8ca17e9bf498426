#!/bin/bash
# tests/farm/crowd_memory_test.sh EXE SRC_DIR WORK_DIR — a 64-character crowd (an 8 x 8 grid of
# OpenArena characters, four models with weapons, each running its own animation, 3 time samples)
# rendered for two frames at a small size: the peak RSS that the frames' sidecars record must stay
# under the bound docs/limits.md states for it (the row "64-character crowd"), which the test reads
# from the doc, so the doc and the test cannot drift apart.
set -u
EXE=$(realpath "$1") SRC=$(realpath "$2") WORK=$(realpath -m "$3")
die() { echo "FAIL: $*"; exit 1; }
"$EXE" render --help >/dev/null 2>&1 || { echo "SKIP: no render command"; exit 77; }
[ -z "${MD3R_SANITIZED:-}" ] || { echo "SKIP: peak RSS under a sanitizer is not the renderer's"; exit 77; }
LIMITS=$SRC/../../docs/limits.md
bound=$(sed -n 's/^| 64-character crowd .*| \([0-9]*\) MB peak RSS .*/\1/p' "$LIMITS")
[ -n "$bound" ] || die "docs/limits.md has no '64-character crowd' row with an 'N MB peak RSS' bound"
rm -rf "$WORK" && mkdir -p "$WORK" || die "cannot create $WORK"
SCENE=$WORK/crowd.toml
{
  printf '[render]\nresolution = [160, 90]\nspp = 2\nmax_depth = 2\n\n[frames]\nrange = "1-2"\nfps = 24\n\n'
  printf '[camera]\nposition = [0.0, 9.0, 16.0]\nlook_at = [0.0, 0.5, 0.0]\nfov = 50\nshutter = [-0.25, 0.25]\ntime_samples = 3\n\n'
  printf '[[light]]\ntype = "environment"\ncolor = [0.5, 0.5, 0.5]\n\n[ground]\n\n'
  models=(sergei sarge kyonshi major)
  weapons=(machinegun rocketl shotgun "")
  anims=(LEGS_RUN LEGS_WALK LEGS_IDLE LEGS_BACK)
  for ((i = 0; i < 64; ++i)); do
    x=$(( (i % 8) * 2 - 7 )) z=$(( (i / 8) * 2 - 7 ))
    printf '[[character]]\nname = "c%d"\nmodel = "%s"\nposition = [%d.0, 0.0, %d.0]\nyaw = %d\n' \
      $i "${models[i % 4]}" $x $z $(( i * 37 % 360 ))
    [ -n "${weapons[(i / 4) % 4]}" ] && printf 'weapon = "%s"\n' "${weapons[(i / 4) % 4]}"
    printf '  [[character.track]]\n  at = %s\n  legs = "%s"\n  torso = "TORSO_STAND"\n\n' "0.0$((i % 10))" "${anims[(i / 2) % 4]}"
  done
} >"$SCENE"
"$EXE" render "$SCENE" --threads 2 --out "$WORK/out/crowd.####.exr" --no-report >"$WORK/log" 2>&1 ||
  { tail -20 "$WORK/log"; die "the crowd render failed"; }
peak=0
for f in 1 2; do
  j=$WORK/out/$(printf 'crowd.%04d.exr.json' $f)
  mb=$(sed -n 's/.*"peak_rss_mb": \([0-9.]*\).*/\1/p' "$j")
  [ -n "$mb" ] || die "$j records no peak_rss_mb"
  peak=$(awk -v a="$peak" -v b="$mb" 'BEGIN{print (b > a) ? b : a}')
done
chars=$(grep -c '^\[\[character\]\]' "$SCENE")
echo "crowd: $chars characters, peak RSS $peak MB (bound $bound MB, docs/limits.md)"
awk -v p="$peak" -v b="$bound" 'BEGIN{exit !(p <= b)}' || die "peak RSS $peak MB is above the documented bound of $bound MB"
awk -v p="$peak" -v b="$bound" 'BEGIN{exit !(p >= b / 4)}' || die "peak RSS $peak MB is under a quarter of the bound: the bound is stale"
echo "PASS: a 64-character crowd peaks at $peak MB, within the documented $bound MB"
