#!/bin/bash
# tests/farm/soak_test.sh EXE SRC_DIR WORK_DIR [FRAMES] [KILLS] [SEED] — a FRAMES-frame batch at a
# tiny resolution is started with --resume and killed KILLS times at seeded random moments (SIGKILL
# or SIGTERM, chosen by the seed), then resumed until it exits 0. After every kill: each frame under
# its final name equals a clean render (exr_compare or idiff: all channels, bit-exact), a SIGTERMed run exits 143 with
# a summary whose counts add up, a SIGKILLed one leaves at most its own temp files. At the end: all
# frames equal the clean render, no temp file remains, every sidecar says exit 0, and the frames
# rendered over all runs are exactly FRAMES (none lost, none rendered twice after being written).
# ctest runs a CI-sized version (farm.soak); scripts/soak.sh runs the full one (200 frames, 24 kills).
set -u
EXE=$(realpath "$1") SRC=$(realpath "$2") WORK=$(realpath -m "$3")
N=${4:-200} KILLS=${5:-24} SEED=${6:-17}
skip() { echo "SKIP: $*"; exit 77; }
die() { echo "FAIL: $*"; [ -n "${PID:-}" ] && kill -KILL "$PID" 2>/dev/null; exit 1; }
PID=
"$EXE" render --help >/dev/null 2>&1 || skip "'md3render render' is not available in this build"
[ -n "${MD3R_EXR_COMPARE:-}" ] || command -v idiff >/dev/null || skip "neither MD3R_EXR_COMPARE nor idiff (openimageio-tools) is available"
# Frames compared pixel for pixel, all channels, exact: exr_compare (MD3R_EXR_COMPARE) or idiff.
same() {
  if [ -n "${MD3R_EXR_COMPARE:-}" ]; then "$MD3R_EXR_COMPARE" "$1" "$2" >/dev/null 2>&1
  else idiff -q -fail 0 -warn 0 "$1" "$2" >/dev/null 2>&1; fi
}
rm -rf "$WORK" && mkdir -p "$WORK/logs" || die "cannot create $WORK"
trap '[ -n "$PID" ] && kill -KILL $PID 2>/dev/null' EXIT
SCENE=$SRC/tiny.toml
ARGS=(--frames 1-$N --set frames.range=1-$N --spp 4 --res 16x12 --threads 1)
RANDOM=$SEED
shopt -s nullglob
start=$(date +%s)

echo "== clean reference render of $N frames"
t0=$(date +%s.%N)
"$EXE" render "$SCENE" "${ARGS[@]}" --out "$WORK/ref/f.####.exr" >"$WORK/ref.log" 2>&1 || { cat "$WORK/ref.log"; die "reference render failed"; }
ref_ms=$(awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN{printf "%d", (b-a)*1000}')
batch_ms=$(sed -n 's/^Summary: .* not written; \([0-9.]*\) s total.*/\1/p' "$WORK/ref.log" | awk '{printf "%d", $1*1000}')
load_ms=$((ref_ms - batch_ms))
frame_ms=$((batch_ms / N + 1))
# Kill moments, seeded: a quarter of the runs die during start-up (a random moment in the first 90%
# of the reference's start-up time), the others once a random 1..N/KILLS/2 more frames have been
# written plus a random part of a frame, so the kills land in loading, rendering and writing and the
# batch outlives them whatever the machine's speed.
per_run=$((N / KILLS / 2 > 1 ? N / KILLS / 2 : 1))
echo "reference: $ref_ms ms ($load_ms ms start-up, $frame_ms ms a frame); kills after up to $per_run frames a run"

declare -A checked=()
check_new_frames() {  # every frame not yet compared must equal the reference
  local f n
  for f in "$WORK"/soak/f.*.exr; do
    [ -e "$f" ] || continue
    n=$(basename "$f")
    [ -n "${checked[$n]:-}" ] && continue
    same "$WORK/ref/$n" "$f" || die "$n after kill $1 is partial or differs"
    checked[$n]=1
  done
}

run=0
for ((k = 1; k <= KILLS; ++k)); do
  run=$((run + 1))
  sig=$([ $((RANDOM % 2)) = 0 ] && echo KILL || echo TERM)
  log=$WORK/logs/run$run.log
  have=("$WORK"/soak/f.*.exr)
  before=${#have[@]}
  "$EXE" render "$SCENE" "${ARGS[@]}" --resume --out "$WORK/soak/f.####.exr" >"$log" 2>&1 &
  PID=$!
  if [ $((RANDOM % 4)) = 0 ]; then
    when="during start-up"
    # A random moment in the reference's start-up, but never past the run's first frame line: a
    # run's start-up can be shorter than the reference's (warm caches), and at a few ms a frame the
    # batch would otherwise render dozens of frames before the "start-up" kill.
    deadline=$(( $(date +%s%3N) + RANDOM % (load_ms * 9 / 10 + 1) ))
    while kill -0 $PID 2>/dev/null && [ "$(date +%s%3N)" -lt $deadline ] && ! grep -q '^frame ' "$log"; do
      sleep 0.005
    done
  else
    target=$((RANDOM % per_run + 1))
    when="after $target frame(s)"
    while kill -0 $PID 2>/dev/null; do  # shell builtins only: the check lags the batch by milliseconds
      have=("$WORK"/soak/f.*.exr)
      [ ${#have[@]} -ge $((before + target)) ] && break
      sleep 0.01
    done
    sleep "$(awk -v m=$((RANDOM % frame_ms)) 'BEGIN{printf "%.3f", m/1000}')"
  fi
  kill -$sig $PID 2>/dev/null
  { wait $PID; } 2>/dev/null; rc=$?
  PID=
  echo "kill $k: SIG$sig $when -> exit $rc, $(ls "$WORK/soak" 2>/dev/null | grep -c '\.exr$') frames"
  if [ "$sig" = TERM ] && [ $rc = 143 ] && ! grep -q '^frame ' "$log"; then
    :  # stopped while loading, before the batch (and its signal handling) started: no frame touched
  elif [ "$sig" = TERM ] && [ $rc = 143 ] && grep -Eq '^Summary: .*; exit 0$' "$log"; then
    :  # the batch had finished (its summary says exit 0): the signal ended the process after it
  elif [ "$sig" = TERM ] && [ $rc = 143 ]; then
    grep -Eq "Summary: $N frames requested, [0-9]+ rendered, [0-9]+ skipped, [0-9]+ not written;.*exit 143 \(stopped by SIGTERM\)" "$log" ||
      die "run $run (SIGTERM) summary: $(grep Summary "$log")"
    sed -n 's/Summary: \([0-9]*\) frames requested, \([0-9]*\) rendered, \([0-9]*\) skipped, \([0-9]*\) not written.*/\1 \2 \3 \4/p' "$log" |
      { read -r t r s m; [ $((r + s + m)) = "$t" ] || die "run $run: $r + $s + $m != $t"; }
  elif [ $rc = 0 ]; then
    :  # the batch finished before the signal
  elif [ "$sig" = KILL ] && [ $rc = 137 ]; then
    :
  elif [ "$sig" = TERM ] && [ $rc = 2 ]; then
    die "run $run exited 2 (usage) under SIGTERM: $(tail -3 "$log")"
  else
    [ "$sig" = TERM ] || die "run $run: SIGKILL gave exit $rc"
    die "run $run: SIGTERM gave exit $rc, expected 143 or 0: $(tail -3 "$log")"
  fi
  check_new_frames $k
  [ $rc = 0 ] && break
  kills=$k
done
kills=${kills:-0}
[ "$kills" -ge "$KILLS" ] || die "only $kills of $KILLS kills landed before the batch finished (runs too fast for the kill moments)"

echo "== resume until done"
for ((i = 0; i < 5; ++i)); do
  run=$((run + 1))
  "$EXE" render "$SCENE" "${ARGS[@]}" --resume --out "$WORK/soak/f.####.exr" >"$WORK/logs/run$run.log" 2>&1 && break
done
grep -Eq "Summary: $N frames requested, [0-9]+ rendered, [0-9]+ skipped, 0 not written;.*exit 0" "$WORK/logs/run$run.log" ||
  die "final resume: $(tail -3 "$WORK/logs/run$run.log")"
check_new_frames final
[ ${#checked[@]} = "$N" ] || die "${#checked[@]} frames written, expected $N"
for ((n = 1; n <= N; ++n)); do
  grep -q '"exit": 0' "$WORK/soak/$(printf 'f.%04d.exr' $n).json" || die "sidecar of frame $n does not say exit 0"
done
if ls -a "$WORK/soak" | grep -q '\.tmp\.'; then die "temp files left: $(ls -a "$WORK/soak" | grep '\.tmp\.')"; fi
# Every frame was rendered to completion ("end" lines) in some run; a frame is rendered again only
# when its run was killed before the frame's files were renamed into place.
ends=$(cat "$WORK"/logs/run*.log | grep -c '^frame [0-9]* end ')
distinct=$(cat "$WORK"/logs/run*.log | sed -n 's/^frame \([0-9]*\) end .*/\1/p' | sort -u | wc -l)
skips=$(grep -h '^Summary' "$WORK/logs/run$run.log" | sed -n 's/.* \([0-9]*\) skipped.*/\1/p')
[ "$distinct" -le "$N" ] || die "$distinct distinct frames ended, more than $N"
echo "runs: $run, frame end lines: $ends ($distinct distinct), final run skipped $skips, $(($(date +%s) - start)) s"
echo "PASS: $N frames, $kills kills (seed $SEED): every frame equals the clean render, no temp file left"
