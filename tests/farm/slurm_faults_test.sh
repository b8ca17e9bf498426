#!/bin/bash
# tests/farm/slurm_faults_test.sh EXE SRC_DIR WORK_DIR — Slurm faults on a real single-node cluster
# (slurm_cluster.sh, its own port): a 6-frame job array (chunk 2) has its task 0 requeued with
# `scontrol requeue` while it renders frame 1, and its task 1 cancelled with `scancel` while it
# renders frame 3. `farm-status` must exit non-zero while tasks still run and after they end with
# frames 3-4 missing (listed exactly); a resubmission must render only frames 3 and 4 and make
# `submit --wait` exit 0; every frame must equal a local render (bit-exact, all channels).
# Exit 77 (skipped) without root or Slurm. Stops only the daemons it started.
set -u
EXE=$(realpath "$1") SRC=$(realpath "$2") WORK=$(realpath -m "$3")
skip() { echo "SKIP: $*"; exit 77; }
die() { echo "FAIL: $*"; [ -n "${CLUSTER:-}" ] && tail -20 "$CLUSTER/log/slurmctld.log" 2>/dev/null; exit 1; }
[ "$(id -u)" = 0 ] || skip "needs root (slurmd and munged run as root here)"
"$EXE" render --help >/dev/null 2>&1 || skip "'md3render render' is not available in this build"
for c in slurmctld slurmd sbatch munged scontrol; do command -v $c >/dev/null || skip "$c is not installed (farm.slurm installs Slurm)"; done
[ -n "${MD3R_EXR_COMPARE:-}" ] || command -v idiff >/dev/null || skip "neither MD3R_EXR_COMPARE nor idiff is available"
same() {
  if [ -n "${MD3R_EXR_COMPARE:-}" ]; then "$MD3R_EXR_COMPARE" "$1" "$2" >/dev/null 2>&1
  else idiff -q -fail 0 -warn 0 "$1" "$2" >/dev/null 2>&1; fi
}
rm -rf "$WORK" && mkdir -p "$WORK" || die "cannot create $WORK"
CLUSTER=$(mktemp -d /tmp/md3r-slurmf.XXXXXX)
cleanup() { bash "$SRC/slurm_cluster.sh" stop "$CLUSTER"; rm -rf "$CLUSTER"; }
trap cleanup EXIT
export SLURM_LOCAL_PORT=${MD3R_SLURM_FAULTS_PORT:-6837}
bash "$SRC/slurm_cluster.sh" start "$CLUSTER" || { tail -5 "$CLUSTER"/log/*.log 2>/dev/null; skip "the Slurm cluster did not start"; }
export SLURM_CONF=$CLUSTER/slurm.conf

# tiny.toml with uniform spp (every pixel all 48 samples, not adaptive): about a second a frame, time to act mid-frame
SCENE=$WORK/tiny.toml
sed 's/^max_depth = 2$/max_depth = 2\nadaptive = false/' "$SRC/tiny.toml" >"$SCENE"
grep -q '^adaptive = false$' "$SCENE" || die "could not write $SCENE"
RARGS=(--spp 48 --res 96x72 --threads 1)
OUT=$WORK/farm/f.####.exr
SUB=(submit slurm "$SCENE" --frames 1-6 --chunk 2 --max-parallel 2 --out "$OUT" "${RARGS[@]}" --log-dir "$WORK/logs")
STATUS=(farm-status --scene "$SCENE" --frames 1-6 --out "$OUT")
echo "== local reference render"
"$EXE" render "$SCENE" --frames 1-6 "${RARGS[@]}" --out "$WORK/ref/f.####.exr" >"$WORK/ref.log" 2>&1 || { cat "$WORK/ref.log"; die "local render failed"; }

wait_for() {  # $1 = file, $2 = pattern: up to 60 s
  local i
  for ((i = 0; i < 600; ++i)); do grep -q "$2" "$1" 2>/dev/null && return 0; sleep 0.1; done
  die "never saw '$2' in $1"
}

echo "== submit, requeue task 0 mid-frame, cancel task 1 mid-frame"
cd "$WORK" || die "cd"
"$EXE" "${SUB[@]}" >"$WORK/submit1.out" 2>&1 || { cat "$WORK/submit1.out"; die "submit failed"; }
JOB=$(head -1 "$WORK/submit1.out")
[[ $JOB =~ ^[0-9]+$ ]] || die "no job id: $(cat "$WORK/submit1.out")"
wait_for "$WORK/logs/md3render_${JOB}_0.log" "frame 1 start"
scontrol requeue "${JOB}_0" || die "scontrol requeue ${JOB}_0 failed"
wait_for "$WORK/logs/md3render_${JOB}_1.log" "frame 3 start"
scancel "${JOB}_1" || die "scancel ${JOB}_1 failed"
"$EXE" "${STATUS[@]}" "$JOB" --no-wait >"$WORK/status-running.out" 2>&1
rc=$?
cat "$WORK/status-running.out"
[ $rc != 0 ] || die "farm-status --no-wait exited 0 while frames are missing"

echo "== farm-status waits for the job, releases the requeued task, lists the missing frames"
"$EXE" "${STATUS[@]}" "$JOB" --release-requeued --timeout 150 >"$WORK/status1.out" 2>&1
rc=$?
cat "$WORK/status1.out"
[ $rc = 1 ] || die "farm-status exited $rc with frames 3-4 missing, expected 1"
grep -q "^frames: 4/6 written, missing 3-4; 1 task not completed$" "$WORK/status1.out" || die "farm-status does not list exactly frames 3-4 as missing"
grep -q "^task 0 (job .*): COMPLETED exit 0:0 restarts 1" "$WORK/status1.out" || die "task 0 is not shown COMPLETED after 1 restart"
grep -q "^task 1 (job .*): CANCELLED" "$WORK/status1.out" || die "task 1 is not shown CANCELLED"
for f in 3 4; do [ ! -e "$WORK/farm/$(printf 'f.%04d.exr' $f)" ] || die "frame $f exists after its task was cancelled"; done
if ls -a "$WORK/farm" | grep -q '\.tmp\.'; then echo "note: the cancelled task left $(ls -a "$WORK/farm" | grep -c '\.tmp\.') temp file(s) (removed by the next batch)"; fi

echo "== resubmission renders only the missing frames"
"$EXE" "${SUB[@]}" --wait --timeout 150 --release-requeued >"$WORK/submit2.out" 2>&1
rc=$?
cat "$WORK/submit2.out"
[ $rc = 0 ] || die "resubmission: submit --wait exited $rc"
JOB2=$(head -1 "$WORK/submit2.out")
grep -q "frames: 6/6 written" "$WORK/submit2.out" || die "resubmission: not 6/6 written"
rendered=$(cat "$WORK"/logs/md3render_"${JOB2}"_*.log | sed -n 's/^frame \([0-9]*\) end .*/\1/p' | sort -n | tr '\n' ' ')
[ "$rendered" = "3 4 " ] || die "resubmission rendered frames '$rendered', expected only 3 4"
[ "$(cat "$WORK"/logs/md3render_"${JOB2}"_*.log | grep -c 'skipped, exists')" = 4 ] || die "resubmission did not skip the 4 written frames"
for f in 1 2 3 4 5 6; do
  n=$(printf 'f.%04d.exr' $f)
  same "$WORK/ref/$n" "$WORK/farm/$n" || die "$n differs from the local render"
done
if ls -a "$WORK/farm" | grep -q '\.tmp\.'; then die "temp files left after the resubmission"; fi
"$EXE" "${STATUS[@]}" "$JOB2" --no-wait >/dev/null || die "farm-status exits non-zero with all frames written"
echo "PASS: requeue and cancel mid-frame: farm-status listed frames 3-4 missing (exit 1); the resubmission rendered only 3-4; all frames identical"
