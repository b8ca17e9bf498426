# tests/bench/bench_common.sh — helpers shared by the benchmark-suite scripts (bench_anim.sh,
# bench_crowd.sh, bench_limit.sh, bench_scaling.sh; sourced, not run): paths, Debian installs,
# medians, noise between two seeds' EXRs (RMSE / sqrt 2, RGB, as bench_peer.sh), sidecar fields.
# Expects $root and $build set by the caller.
md3r="$build/renderer/cli/md3render"
[ -x "$md3r" ] || { echo "$(basename "$0"): build md3render first (scripts/build.sh)" >&2; exit 1; }
export MD3R_RECORD_RAYS=   # never record unless a script asks for it on one command

# apt_need COMMAND PACKAGE...: installs the Debian packages when COMMAND is missing.
apt_need() {
  command -v "$1" >/dev/null && return 0
  shift
  local as_root=(); [ "$(id -u)" -eq 0 ] || as_root=(sudo -E)
  DEBIAN_FRONTEND=noninteractive "${as_root[@]}" apt-get install -y -qq --no-install-recommends "$@"
}
apt_need oiiotool openimageio-tools
apt_need python3 python3-minimal

median() { sort -g | awk '{a[NR]=$1} END {if (NR == 0) print "nan"; else print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2}'; }
rms() { oiiotool "$1" --ch R,G,B "$2" --ch R,G,B --diff 2>&1 | sed -n 's/.*RMS error = \([0-9.e+-]*\).*/\1/p'; }
seed_noise() { awk -v e="$(rms "$1" "$2")" 'BEGIN {printf "%.5f", e / sqrt(2)}'; }
# sidecar_field FIELD FILE.json...: one value per sidecar (md3render's per-frame stats).
sidecar_field() {
  local f="$1"; shift
  python3 -c 'import json, sys
for p in sys.argv[2:]:
    print(json.load(open(p))[sys.argv[1]])' "$f" "$@"
}
host_line() {
  echo "$(uname -n), $(nproc) cores ($(sed -n 's/^model name[^:]*: //p' /proc/cpuinfo | head -1)), $(date -u +%Y-%m-%dT%H:%MZ), commit $(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo '?'), load $(cut -d' ' -f1-3 /proc/loadavg)"
}
