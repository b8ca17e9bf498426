#!/bin/bash
# tests/farm/kill_test.sh EXE SRC_DIR WORK_DIR — a SIGKILLed batch leaves no partial frame, and
# `render --resume` completes it with frames whose pixels equal a clean render's (idiff, all channels;
# file bytes differ because the EXR metadata holds render seconds).
set -u
EXE=$(realpath "$1") SRC=$(realpath "$2") WORK=$(realpath -m "$3")
skip() { echo "SKIP: $*"; exit 77; }
die() { echo "FAIL: $*"; exit 1; }
"$EXE" render --help >/dev/null 2>&1 || skip "'md3render render' is not available in this build"
command -v idiff >/dev/null || skip "idiff (openimageio-tools) is not installed"
rm -rf "$WORK" && mkdir -p "$WORK" || die "cannot create $WORK"
SCENE=$SRC/tiny.toml
ARGS=(--frames 1-6 --spp 8 --res 160x120)  # about 0.3 s per frame: long enough to kill mid-frame

echo "== clean reference render"
"$EXE" render "$SCENE" "${ARGS[@]}" --out "$WORK/ref/f.####.exr" >"$WORK/ref.log" 2>&1 || { cat "$WORK/ref.log"; die "reference render failed"; }

# Every final-named frame present must be complete: identical pixels to the reference.
check_no_partial() {
  local f n
  for f in "$WORK"/kill/f.*.exr; do
    [ -e "$f" ] || continue
    n=$(basename "$f")
    idiff -q -fail 0 -warn 0 "$WORK/ref/$n" "$f" >/dev/null 2>&1 || die "$n after SIGKILL ($1) is partial or differs"
  done
}

run_and_kill() {  # $1 = description, $2 = shell condition that triggers the kill
  "$EXE" render "$SCENE" "${ARGS[@]}" --out "$WORK/kill/f.####.exr" >"$WORK/kill.log" 2>&1 &
  local pid=$! i
  for ((i = 0; i < 6000; ++i)); do
    eval "$2" && break
    kill -0 $pid 2>/dev/null || break
    sleep 0.005
  done
  kill -KILL $pid 2>/dev/null
  wait $pid 2>/dev/null
  echo "killed $1: $(ls "$WORK/kill" 2>/dev/null | grep -c '\.exr$') exr files, $(ls -a "$WORK/kill" 2>/dev/null | grep -c '\.tmp\.') temp files"
  check_no_partial "$1"
}

echo "== SIGKILL while frame 2 renders"
run_and_kill "mid-render of frame 2" 'grep -q "frame 2 start" "$WORK/kill.log" 2>/dev/null'
echo "== SIGKILL while a temp file is being written"
run_and_kill "during a write" 'compgen -G "$WORK/kill/.f.*.tmp.*" >/dev/null'
for d in 0.05 0.2 0.5 1.0; do
  echo "== SIGKILL after ${d}s"
  n=$(awk "BEGIN{print int($d/0.005)}")
  run_and_kill "after ${d}s" "[ \$i -ge $n ]"
done

echo "== resume"
"$EXE" render "$SCENE" "${ARGS[@]}" --resume --out "$WORK/kill/f.####.exr" >"$WORK/resume.log" 2>&1 || { cat "$WORK/resume.log"; die "resume failed"; }
for f in 1 2 3 4 5 6; do
  n=$(printf 'f.%04d.exr' $f)
  [ -f "$WORK/kill/$n" ] || die "$n missing after --resume"
  idiff -q -fail 0 -warn 0 "$WORK/ref/$n" "$WORK/kill/$n" >/dev/null 2>&1 || die "$n differs from the clean render"
done
if ls -a "$WORK/kill" | grep -q '\.tmp\.'; then die "stale temp files left after --resume: $(ls -a "$WORK/kill" | grep '\.tmp\.')"; fi
grep -q "skipped" "$WORK/resume.log" || echo "note: resume skipped no frame (every kill came before the first frame was written)"
echo "PASS: no partial frame after SIGKILL; --resume completed 6/6 frames identical to a clean render"
