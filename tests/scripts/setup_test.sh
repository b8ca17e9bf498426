#!/usr/bin/env bash
# tests/scripts/setup_test.sh — scripts/setup.sh's install branch, run for real with fake `id`,
# `dpkg-query`, `apt-get` and `sudo` on a PATH that holds nothing else (so the host's sudo and
# apt-get are never reached). Checks the exact commands run: as root apt-get directly (never sudo,
# never a stray "-E" command); as a user `sudo -E apt-get ...`; as a user without sudo an error;
# nothing at all when every package is installed. Usage: setup_test.sh <repo root> <scratch dir>
set -euo pipefail
root="$1"; scratch="$2"
rm -rf "$scratch"; mkdir -p "$scratch"
fail=0
check() {  # check NAME EXPECTED ACTUAL
  if [ "$2" != "$3" ]; then
    echo "FAIL $1"; echo "--- expected"; printf '%s\n' "$2"; echo "--- got"; printf '%s\n' "$3"; fail=1
  else echo "ok   $1"; fi
}

# A copy of the script with a small package list (comments and blank lines are skipped).
mkdir -p "$scratch/scripts"
cp "$root/scripts/setup.sh" "$scratch/scripts/setup.sh"
printf '# comment\npkg-a\n\n  # indented comment\npkg-b\npkg-installed\n' > "$scratch/scripts/packages.txt"

# make_bin DIR UID WITH_SUDO: a PATH folder with the tools setup.sh needs and the fakes.
make_bin() {
  local bin="$1" uid="$2" with_sudo="$3" t
  mkdir -p "$bin"
  for t in bash sh grep sed dirname cat; do ln -sf "$(command -v "$t")" "$bin/$t"; done
  printf '#!/bin/sh\n[ "$1" = "-u" ] && echo %s || echo fake-id\n' "$uid" > "$bin/id"
  # dpkg-query -W -f='${Status}' PKG: only pkg-installed is installed.
  cat > "$bin/dpkg-query" <<'Q'
#!/bin/sh
for a; do last="$a"; done
[ "$last" = "pkg-installed" ] && { printf 'install ok installed'; exit 0; }
echo "dpkg-query: no packages found matching $last" >&2; exit 1
Q
  cat > "$bin/apt-get" <<'A'
#!/bin/sh
echo "apt-get $* [DEBIAN_FRONTEND=${DEBIAN_FRONTEND:-unset}]" >> "$LOG"
A
  if [ "$with_sudo" = 1 ]; then
    cat > "$bin/sudo" <<'S'
#!/bin/sh
echo "sudo $*" >> "$LOG"
[ "$1" = "-E" ] && shift
exec "$@"
S
  fi
  chmod +x "$bin"/*
}

run_setup() {  # run_setup NAME UID WITH_SUDO -> sets out, rc, log
  local bin="$scratch/$1/bin"
  make_bin "$bin" "$2" "$3"
  export LOG="$scratch/$1/commands.log"; : > "$LOG"
  set +e
  out="$(env -i PATH="$bin" LOG="$LOG" HOME="$scratch" "$bin/bash" "$scratch/scripts/setup.sh" 2>&1)"; rc=$?
  set -e
  log="$(cat "$LOG")"
}

run_setup root 0 1
check "root: exit 0" 0 "$rc"
check "root: apt-get runs directly, no sudo" \
"apt-get update -qq [DEBIAN_FRONTEND=noninteractive]
apt-get install -y -qq --no-install-recommends pkg-a pkg-b [DEBIAN_FRONTEND=noninteractive]" "$log"
check "root: no 'command not found'" "" "$(printf '%s\n' "$out" | grep -E 'not found|-E:' || true)"

run_setup user 1000 1
check "user: exit 0" 0 "$rc"
check "user: sudo -E apt-get" \
"sudo -E apt-get update -qq
apt-get update -qq [DEBIAN_FRONTEND=noninteractive]
sudo -E apt-get install -y -qq --no-install-recommends pkg-a pkg-b
apt-get install -y -qq --no-install-recommends pkg-a pkg-b [DEBIAN_FRONTEND=noninteractive]" "$log"

run_setup nosudo 1000 0
check "user without sudo: exit 1" 1 "$rc"
check "user without sudo: nothing run" "" "$log"
check "user without sudo: names the packages" 1 "$(printf '%s\n' "$out" | grep -c 'not root and no sudo: install as root: pkg-a pkg-b' || true)"

printf 'pkg-installed\n' > "$scratch/scripts/packages.txt"
run_setup installed 0 1
check "all installed: exit 0" 0 "$rc"
check "all installed: nothing run" "" "$log"
check "all installed: says so" "setup: all 1 packages already installed" "$out"

exit "$fail"
