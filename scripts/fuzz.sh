#!/usr/bin/env bash
# scripts/fuzz.sh — build the libFuzzer targets (clang, ASan+UBSan) in build-fuzz/, extract seed corpora
# from the installed OpenArena data into build-fuzz/corpus/<name>/ (never committed), run each fuzzer
# for a fixed time and print executions and coverage per fuzzer.
# Usage: scripts/fuzz.sh [seconds-per-fuzzer (default 60)] [fuzzer names... (default: all)]
# Names: md3 animation_cfg skin shader scene pk3 image gltf frame_spec.
# Env: MD3R_FUZZ_BUILD (build dir, default <repo>/build-fuzz), MD3R_BASEOA (OpenArena baseoa folder),
#      MD3R_FUZZ_JOBS (parallel fuzzers, default 1, at most 2), MD3R_JOBS (build jobs, default 2),
#      MD3R_FUZZ_TEXT_MAX_LEN (longest input for the text formats, default 20000; shorter runs faster),
#      MD3R_FUZZ_RUNS (stop each fuzzer after this many executions, or at the time limit, whichever
#      comes first; default: time only),
#      MD3R_FUZZ_TIMEOUT (seconds per input before libFuzzer reports a hang, default 10; raise it for
#      long runs under nice, where a starved process can exceed 10 s of wall time on a fast input).
# Every run appends one row per fuzzer to <build>/ledger.tsv (date, commit, fuzzer, seconds, executions,
# cov, ft, result) and the summary prints the totals over the ledger: the executions of all runs.
# Exit status: 0 when no fuzzer found anything, 1 otherwise (artifacts in build-fuzz/artifacts/<name>/).
set -euo pipefail
{ # the whole script is parsed before it runs, so editing it during a long run is safe
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
secs="${1:-60}"; shift || true
all=(md3 animation_cfg skin shader scene pk3 image gltf frame_spec)
if [ $# -gt 0 ]; then names=("$@"); else names=("${all[@]}"); fi
bdir="${MD3R_FUZZ_BUILD:-$root/build-fuzz}"
baseoa="${MD3R_BASEOA:-/usr/share/games/openarena/baseoa}"
pjobs="${MD3R_FUZZ_JOBS:-1}"; [ "$pjobs" -gt 2 ] && pjobs=2
for n in "${names[@]}"; do
  case " ${all[*]} " in *" $n "*) ;; *) echo "fuzz.sh: unknown fuzzer '$n' (known: ${all[*]})" >&2; exit 2;; esac
done

# 1. configure + build (clang, sanitizers on the modules, fuzzer-no-link added by tests/fuzz), under
#    a lock so fuzz.sh runs sharing a build dir never build at the same time.
mkdir -p "$bdir"
exec 9>"$bdir/.build.lock"
flock 9
if [ ! -f "$bdir/CMakeCache.txt" ]; then
  CC=clang CXX=clang++ cmake -S "$root" -B "$bdir" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DMD3R_SANITIZE=ON -DMD3R_FUZZ=ON -DMD3R_BUILD_BENCH=OFF >"$bdir.configure.log" 2>&1 \
    || { cat "$bdir.configure.log" >&2; exit 2; }
  rm -f "$bdir.configure.log"
else
  cmake "$bdir" >/dev/null  # re-glob (new targets, e.g. after a pull)
fi
targets=(make_fuzz_seeds); for n in "${names[@]}"; do targets+=("fuzz_$n"); done
cmake --build "$bdir" --target "${targets[@]}" -j "${MD3R_JOBS:-2}" >"$bdir/fuzz-build-$$.log" 2>&1 \
  || { tail -40 "$bdir/fuzz-build-$$.log" >&2; exit 2; }
rm -f "$bdir/fuzz-build-$$.log"
flock -u 9

# 2. seeds: a few real files per format from the installed pk3s (skipped when the data is missing),
#    the unit-test fixtures (make_fuzz_seeds: builder MD3s, zip-builder pk3s, hand-made TGAs), plus
#    the small synthetic seeds committed in tests/fuzz/seeds/<name>/.
corpus="$bdir/corpus"
"$bdir/tests/make_fuzz_seeds" "$corpus" >/dev/null  # built by tests/fuzz/replay.cmake in every build
pk3s=(); [ -d "$baseoa" ] && for p in "$baseoa"/*.pk3; do [ -f "$p" ] && pk3s+=("$p"); done
# extract <name> <regex> <max size> <count> [prefix byte]: the <count> smallest matching entries.
extract() {
  local name="$1" re="$2" maxsz="$3" count="$4" prefix="${5:-}" dir="$corpus/$1" n=0
  local mark="$bdir/corpus-seeded/$name.$(echo "$re" | md5sum | cut -c1-8)"
  mkdir -p "$dir" "$bdir/corpus-seeded"
  { [ "${#pk3s[@]}" -gt 0 ] && [ ! -f "$mark" ]; } || return 0
  while read -r size pk3 entry; do
    [ "$n" -ge "$count" ] && break
    local out="$dir/seed_$(echo "$pk3:$entry" | md5sum | cut -c1-12)"
    if [ -n "$prefix" ]; then printf "\\x$prefix" >"$out"; else : >"$out"; fi
    unzip -p "$pk3" "$entry" >>"$out" 2>/dev/null || rm -f "$out"
    n=$((n + 1))
  done < <(for p in "${pk3s[@]}"; do
             unzip -l "$p" | awk -v p="$p" -v re="$re" -v m="$maxsz" \
               'NF>=4 && $4 ~ re && $1+0 > 0 && $1+0 <= m {print $1, p, $4}'
           done | sort -n | awk 'NR % 3 == 1')  # every third of the smallest: a spread of sizes
  touch "$mark"
}
for n in "${names[@]}"; do
  mkdir -p "$corpus/$n" "$bdir/artifacts/$n"
  case "$n" in
    md3) extract md3 '[.]md3$' 65536 8 ;;
    animation_cfg) extract animation_cfg 'animation[.]cfg$' 20000 6 ;;
    skin) extract skin '[.]skin$' 4096 10 ;;
    shader) extract shader '^scripts/.*[.]shader$' 8192 8 ;;
    scene) for f in "$root"/scenes/*.toml; do [ -f "$f" ] && cp "$f" "$corpus/scene/"; done ;;
    image)
      extract image '[.]tga$' 20000 6 00
      extract image '[.]png$' 20000 4 01
      extract image '[.]jpg$' 20000 4 02 ;;
    pk3)
      if [ "${#pk3s[@]}" -gt 0 ] && [ ! -f "$corpus/pk3/small.pk3" ]; then
        tmp="$(mktemp -d)"
        (cd "$tmp" && unzip -q "${pk3s[0]}" 'models/players/*/animation.cfg' 'models/players/*/head_default.skin' \
           'scripts/player_b*.shader' 2>/dev/null || true
         find . -type f | sort | head -6 >list.txt
         zip -q -X "$corpus/pk3/small.pk3" -@ <list.txt || true
         zip -q -X -0 "$corpus/pk3/stored.pk3" -@ <list.txt || true
         mkdir -p emptydir && zip -q -X "$corpus/pk3/dirs.pk3" emptydir $(head -1 list.txt) || true)
        rm -rf "$tmp"
      fi ;;
  esac
done

# 3. run. Each run appends new inputs to build-fuzz/corpus/<name>/ (the committed seeds are read-only).
max_len() { case "$1" in md3|image|pk3|gltf) echo 65536;; frame_spec) echo 4096;; *) echo "${MD3R_FUZZ_TEXT_MAX_LEN:-20000}";; esac; }
run_one() {
  local n="$1" log="$bdir/fuzz-$1.log" extra=() rc=0
  [ -n "${MD3R_FUZZ_RUNS:-}" ] && extra+=("-runs=$MD3R_FUZZ_RUNS")
  # OIIO keeps caches between images, so per-input leak checks would run a full LSan scan on most
  # image inputs (10x slower); leaks of the image loader are caught by the unit tests under ASan.
  # The exit-time LSan scan is off too: OIIO 2.4 keeps one error string per failed ImageInput in a
  # thread-local table it never frees, reported as leaks once the seeds hold many broken images
  # (openarena-data's pak0.pk3).
  local leaks=1
  [ "$n" = image ] && { extra+=("-detect_leaks=0"); leaks=0; }
  [ -d "$root/tests/fuzz/seeds/$n" ] && extra+=("$root/tests/fuzz/seeds/$n")
  [ -d "$root/tests/fuzz/corpus/$n" ] && extra+=("$root/tests/fuzz/corpus/$n")  # seeds + past findings (ctest replays them)
  ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=$leaks:allocator_may_return_null=1}" \
  UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}" \
    "$bdir/tests/fuzz/fuzz_$n" -max_total_time="$secs" -rss_limit_mb=2048 -timeout="${MD3R_FUZZ_TIMEOUT:-10}" -max_len="$(max_len "$n")" \
      -print_final_stats=1 -artifact_prefix="$bdir/artifacts/$n/" "$corpus/$n" "${extra[@]}" >"$log" 2>&1 || rc=$?
  echo "$rc" >"$bdir/fuzz-$n.rc"
}
rev="$(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo unknown)"
start=$(date +%s)
for n in "${names[@]}"; do rm -f "$bdir/fuzz-$n.rc"; done
running=0
for n in "${names[@]}"; do
  echo "fuzz.sh: running fuzz_$n for ${secs}s" >&2
  run_one "$n" &
  running=$((running + 1))
  if [ "$running" -ge "$pjobs" ]; then wait -n || true; running=$((running - 1)); fi
done
wait || true

# 4. summary table
status=0
printf '%-14s %12s %8s %8s %8s  %s\n' fuzzer executions cov ft corpus result
for n in "${names[@]}"; do
  log="$bdir/fuzz-$n.log"; rc="$(cat "$bdir/fuzz-$n.rc" 2>/dev/null || echo 99)"
  execs="$(grep -Eo 'stat::number_of_executed_units: *[0-9]+' "$log" | grep -Eo '[0-9]+$' | tail -1 || true)"
  last="$(grep -E '^#[0-9]+' "$log" | tail -1 || true)"
  [ -z "$execs" ] && execs="$(echo "$last" | grep -Eo '^#[0-9]+' | tr -d '#' || true)"
  cov="$(echo "$last" | grep -Eo 'cov: [0-9]+' | grep -Eo '[0-9]+' || true)"
  ft="$(echo "$last" | grep -Eo 'ft: [0-9]+' | grep -Eo '[0-9]+' || true)"
  files="$(find "$corpus/$n" -type f | wc -l)"
  result=ok
  # Triage of slow-unit/timeout artifacts: an input that reruns alone in under 2 s was slow only
  # because the machine starved the fuzzer (nice, parallel builds); it is moved to starved/ and
  # listed, not counted as a finding. Anything else (crash, leak, real hang) stays a finding.
  # rc 70: libFuzzer's timeout exit; 72: interrupted (SIGINT), which is not a finding by itself.
  if [ "$rc" = 0 ] || [ "$rc" = 70 ] || [ "$rc" = 72 ]; then
    shopt -s nullglob
    for a in "$bdir/artifacts/$n"/slow-unit-* "$bdir/artifacts/$n"/timeout-*; do
      t0=$(date +%s%N)
      if timeout 20 "$bdir/tests/fuzz/fuzz_$n" "$a" >/dev/null 2>&1 && [ $(( ($(date +%s%N) - t0) / 1000000 )) -lt 2000 ]; then
        mkdir -p "$bdir/artifacts/$n/starved"; mv "$a" "$bdir/artifacts/$n/starved/"
        echo "fuzz.sh: $n: $(basename "$a") reruns alone in $(( ($(date +%s%N) - t0) / 1000000 )) ms: starved, not a finding" >&2
      fi
    done
    shopt -u nullglob
    if [ -z "$(find "$bdir/artifacts/$n" -maxdepth 1 -type f)" ]; then
      case "$rc" in 70) rc=0; result=ok-starved;; 72) rc=0; result=ok-interrupted;; esac
    fi
  fi
  if [ "$rc" != 0 ] || [ -n "$(find "$bdir/artifacts/$n" -maxdepth 1 -type f)" ]; then
    result="FINDING (rc $rc, see $log and $bdir/artifacts/$n/)"; status=1
  fi
  printf '%-14s %12s %8s %8s %8s  %s\n' "$n" "${execs:-?}" "${cov:-?}" "${ft:-?}" "$files" "$result"
  printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$(date -u +%FT%TZ)" "$rev" "$n" "$secs" "${execs:-0}" "${cov:-0}" \
    "${ft:-0}" "${result%% *}" >>"$bdir/ledger.tsv"
done
echo "totals over $bdir/ledger.tsv (all runs):"
awk -F'\t' '{ e[$3] += $5; r[$3]++; if ($6 > c[$3]) c[$3] = $6; if ($8 ~ /^FINDING/) f[$3]++ }
  END { for (n in e) printf "  %-14s %12d executions in %d runs, max cov %d, findings %d\n", n, e[n], r[n], c[n], f[n] + 0 }' \
  "$bdir/ledger.tsv" | sort
echo "fuzz.sh: $(( $(date +%s) - start ))s of fuzzing" >&2
exit $status
}
