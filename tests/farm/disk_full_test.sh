#!/bin/bash
# tests/farm/disk_full_test.sh EXE SRC_DIR WORK_DIR — a batch rendering into a full disk (a tmpfs this
# test mounts, sized in pages from a reference render's files): the frame that does not fit fails
# with a message naming its file and "No space left on device", leaves no temporary or partial file,
# the batch exits 75 (transient, docs/farm.md), and `--resume` after the mount is enlarged completes
# it with frames whose pixels equal a clean render's (exr_compare or idiff: all channels, bit-exact). Two fills: space
# runs out inside the third EXR, and right after the third EXR (its stats sidecar does not fit).
# Needs root (mount); exit 77 (skipped) otherwise. The mount is removed on every exit path.
set -u
EXE=$(realpath "$1") SRC=$(realpath "$2") WORK=$(realpath -m "$3")
skip() { echo "SKIP: $*"; exit 77; }
die() { echo "FAIL: $*"; exit 1; }
[ "$(id -u)" = 0 ] || skip "needs root to mount a small tmpfs (CI runs as root)"
"$EXE" render --help >/dev/null 2>&1 || skip "'md3render render' is not available in this build"
[ -n "${MD3R_EXR_COMPARE:-}" ] || command -v idiff >/dev/null || skip "neither MD3R_EXR_COMPARE nor idiff (openimageio-tools) is available"
# Frames compared pixel for pixel, all channels, exact: exr_compare (MD3R_EXR_COMPARE) or idiff.
same() {
  if [ -n "${MD3R_EXR_COMPARE:-}" ]; then "$MD3R_EXR_COMPARE" "$1" "$2" >/dev/null 2>&1
  else idiff -q -fail 0 -warn 0 "$1" "$2" >/dev/null 2>&1; fi
}
rm -rf "$WORK" && mkdir -p "$WORK/mnt" || die "cannot create $WORK"
MNT=$WORK/mnt
cleanup() { mountpoint -q "$MNT" && umount "$MNT"; }
trap cleanup EXIT
SCENE=$SRC/tiny.toml
ARGS=(--frames 1-6 --spp 2 --res 48x36)
PAGE=$(getconf PAGESIZE)

echo "== clean reference render"
"$EXE" render "$SCENE" "${ARGS[@]}" --out "$WORK/ref/f.####.exr" >"$WORK/ref.log" 2>&1 || { cat "$WORK/ref.log"; die "reference render failed"; }
pages() { local s; s=$(stat -c %s "$1") || die "no $1"; echo $(((s + PAGE - 1) / PAGE)); }
# Pages the files of frames 1..$1 take (EXR, preview if any, sidecar), as tmpfs counts them.
frame_pages() {
  local n=0 f i
  for ((i = 1; i <= $1; ++i)); do
    for f in "$WORK"/ref/f.$(printf %04d $i).*; do n=$((n + $(pages "$f"))); done
  done
  echo $n
}
exr3=$(pages "$WORK/ref/f.0003.exr")
[ "$exr3" -ge 2 ] || die "frame 3's EXR is one page; the fill below needs at least two"

# $1 = label, $2 = tmpfs pages, $3 = the file whose write must fail (name only).
fill_and_resume() {
  local label=$1 size=$(($2 * PAGE)) want=$3 out rc f n
  echo "== $label: tmpfs of $2 pages"
  mount -t tmpfs -o size=$size,mode=0755 md3r-diskfull "$MNT" || skip "mount -t tmpfs failed (no CAP_SYS_ADMIN here?)"
  out=$MNT/out/f.####.exr
  "$EXE" render "$SCENE" "${ARGS[@]}" --out "$out" >"$WORK/$label.log" 2>"$WORK/$label.err"
  rc=$?
  cat "$WORK/$label.err"
  [ $rc = 75 ] || die "$label: exit $rc, expected 75 (ENOSPC is transient)"
  grep -q "No space left on device" "$WORK/$label.err" || die "$label: no 'No space left on device' in the error"
  grep -q "$MNT/out/$want" "$WORK/$label.err" || die "$label: the error does not name $MNT/out/$want"
  grep -q "Summary: 6 frames requested, .* rendered, 0 skipped, .* not written; .*exit 75" "$WORK/$label.log" ||
    die "$label: summary line missing or wrong: $(grep Summary "$WORK/$label.log")"
  if ls -a "$MNT/out" | grep -q '\.tmp\.'; then die "$label: temp files left: $(ls -a "$MNT/out" | grep '\.tmp\.')"; fi
  [ ! -e "$MNT/out/f.0003.exr" ] || [ -e "$MNT/out/f.0003.exr.json" ] || die "$label: f.0003.exr kept without its sidecar"
  for f in "$MNT"/out/f.*.exr; do  # whatever was written is complete
    same "$WORK/ref/$(basename "$f")" "$f" || die "$label: $(basename "$f") is partial or differs"
  done
  mount -o remount,size=$((64 << 20)) "$MNT" || die "remount failed"
  "$EXE" render "$SCENE" "${ARGS[@]}" --resume --out "$out" >"$WORK/$label.resume.log" 2>&1 || { cat "$WORK/$label.resume.log"; die "$label: --resume after freeing space failed"; }
  grep -q "Summary: 6 frames requested, 4 rendered, 2 skipped, 0 not written; .*exit 0" "$WORK/$label.resume.log" ||
    die "$label: resume summary: $(grep Summary "$WORK/$label.resume.log")"
  for ((n = 1; n <= 6; ++n)); do
    f=$(printf 'f.%04d.exr' $n)
    same "$WORK/ref/$f" "$MNT/out/$f" || die "$label: $f differs from the clean render after --resume"
    grep -q '"exit": 0' "$MNT/out/$f.json" || die "$label: $f.json does not say exit 0: $(cat "$MNT/out/$f.json")"
  done
  if ls -a "$MNT/out" | grep -q '\.tmp\.'; then die "$label: temp files left after --resume"; fi
  umount "$MNT" || die "umount failed"
  echo "$label: ok"
}

# Two frames fit, the third EXR gets half its pages: the EXR write itself fails.
fill_and_resume exr-write $(($(frame_pages 2) + exr3 / 2)) f.0003.exr
# Two frames and the third EXR fit, its sidecar does not: the frame must not count as written.
fill_and_resume sidecar-write $(($(frame_pages 2) + exr3)) f.0003.exr.json
echo "PASS: a full disk fails the frame with ENOSPC named, exit 75, no temp or partial file; --resume completes identical frames"
