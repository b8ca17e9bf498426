#!/bin/bash
# tests/farm/slurm_test.sh EXE SRC_DIR WORK_DIR — the real thing: a single-node Slurm cluster on
# loopback renders 6 frames as a job array (chunk 2, at most 2 tasks at once) submitted with
# `md3render submit slurm --wait`; the chunk holding frames 3-4 fails once with exit 75 (a wrapper
# executable, state in a marker file since a requeue reruns the stored script) and Slurm's
# RequeueExit=75 requeues it; every frame must equal a local render pixel for pixel.
# Exit 77 (skipped) when Slurm cannot be installed or started. Stops only the daemons it started.
set -u
EXE=$(realpath "$1") SRC=$(realpath "$2") WORK=$(realpath -m "$3")
skip() { echo "SKIP: $*"; exit 77; }
die() { echo "FAIL: $*"; [ -n "${CLUSTER:-}" ] && tail -20 "$CLUSTER/log/slurmctld.log" 2>/dev/null; exit 1; }
[ "$(id -u)" = 0 ] || skip "needs root (slurmd and munged run as root here)"
"$EXE" render --help >/dev/null 2>&1 || skip "'md3render render' is not available in this build"
command -v idiff >/dev/null || skip "idiff (openimageio-tools) is not installed"
if ! command -v slurmctld >/dev/null || ! command -v slurmd >/dev/null || ! command -v sbatch >/dev/null || ! command -v munged >/dev/null; then
  echo "installing slurm (slurmctld slurmd slurm-client munge)"
  DEBIAN_FRONTEND=noninteractive timeout 900 apt-get install -y -o DPkg::Lock::Timeout=600 slurmctld slurmd slurm-client munge \
    >/tmp/md3r-slurm-apt.log 2>&1 || skip "apt-get install slurm failed (see /tmp/md3r-slurm-apt.log)"
fi
rm -rf "$WORK" && mkdir -p "$WORK" || die "cannot create $WORK"
# The munge socket path must stay under 108 bytes: keep the cluster in a short /tmp folder.
CLUSTER=$(mktemp -d /tmp/md3r-slurm.XXXXXX)
cleanup() { bash "$SRC/slurm_cluster.sh" stop "$CLUSTER"; rm -rf "$CLUSTER"; }
trap cleanup EXIT
bash "$SRC/slurm_cluster.sh" start "$CLUSTER" || { tail -5 "$CLUSTER"/log/*.log 2>/dev/null; skip "the Slurm cluster did not start"; }
export SLURM_CONF=$CLUSTER/slurm.conf

SCENE=$SRC/tiny.toml
RARGS=(--spp 2 --res 48x36)
echo "== local reference render"
"$EXE" render "$SCENE" --frames 1-6 "${RARGS[@]}" --out "$WORK/ref/f.####.exr" >"$WORK/ref.log" 2>&1 || { cat "$WORK/ref.log"; die "local render failed"; }

# The executable the tasks run: exits 75 once for the chunk 3-4, then behaves.
WRAP=$WORK/md3render-flaky
cat >"$WRAP" <<WRAPPER
#!/bin/bash
case " \$* " in
  *" --frames 3-4"*) if [ ! -e "$WORK/failed-once" ]; then touch "$WORK/failed-once"; echo "flaky: transient failure" >&2; exit 75; fi ;;
esac
exec "$EXE" "\$@"
WRAPPER
chmod +x "$WRAP"

echo "== dry run"
"$EXE" submit slurm "$SCENE" --frames 1-6 --chunk 2 --max-parallel 2 --dry-run >"$WORK/dry.sbatch" || die "dry run failed"
grep -q '^#SBATCH --array=0-2%2$' "$WORK/dry.sbatch" || die "dry run: no --array=0-2%2 line"

echo "== submit --wait"
START=$(date +%s)
cd "$WORK" || die "cd"
"$EXE" submit slurm "$SCENE" --frames 1-6 --chunk 2 --max-parallel 2 --exe "$WRAP" --out "$WORK/farm/f.####.exr" \
  "${RARGS[@]}" --log-dir "$WORK/logs" --wait --timeout 150 --release-requeued >"$WORK/submit.out" 2>"$WORK/submit.err"
rc=$?
cat "$WORK/submit.out" "$WORK/submit.err"
[ $rc = 0 ] || { tail -n 30 "$WORK"/logs/*.log; die "submit --wait exited $rc"; }
JOB=$(head -1 "$WORK/submit.out")
echo "job $JOB done in $(($(date +%s) - START)) s"
[ -e "$WORK/failed-once" ] || die "the flaky chunk never ran"
grep -q "restarts 1" "$WORK/submit.out" || die "no task shows a requeue (restarts 1)"
grep -q "frames: 6/6 written" "$WORK/submit.out" || die "not every frame reported written"
# submit --wait writes the batch report of the whole array when it is done.
grep -q "^report: $WORK/farm/report.html" "$WORK/submit.out" || die "submit --wait wrote no report"
grep -q '<td id="rendered">6</td>' "$WORK/farm/report.html" || die "the report does not count 6 rendered frames"
ls "$WORK"/logs/md3render_"${JOB}"_*.log >/dev/null 2>&1 || die "no per-task logs md3render_${JOB}_<task>.log"
grep -q "Progress: 100%" "$WORK"/logs/md3render_"${JOB}"_0.log || die "task log has no Progress lines"
for f in 1 2 3 4 5 6; do
  n=$(printf 'f.%04d.exr' $f)
  [ -f "$WORK/farm/$n" ] || die "$n missing"
  idiff -q -fail 0 -warn 0 "$WORK/ref/$n" "$WORK/farm/$n" >/dev/null 2>&1 || die "$n from the farm differs from the local render"
done
"$EXE" farm-status "$JOB" --scene "$SCENE" --frames 1-6 --out "$WORK/farm/f.####.exr" --no-wait >"$WORK/status.out" || die "farm-status says frames are missing"
"$EXE" farm-status "$JOB" --scene "$SCENE" --frames 1-8 --out "$WORK/farm/f.####.exr" --no-wait >/dev/null && die "farm-status exit 0 with frames 7-8 missing"
echo "PASS: 6 frames via a Slurm job array, one task requeued after exit 75, all identical to a local render"
