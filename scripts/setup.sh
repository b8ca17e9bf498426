#!/usr/bin/env bash
# Installs every Debian 12 package md3render needs (build deps, test tools, OpenArena data).
# Idempotent: packages already installed are not fetched again. Run as root or with sudo.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
mapfile -t pkgs < <(grep -v '^\s*#' "$here/packages.txt" | sed '/^\s*$/d')

missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#pkgs[@]} packages already installed"
  exit 0
fi
# As root apt-get runs directly; otherwise through sudo, which must keep DEBIAN_FRONTEND. The command is
# an array so that an empty prefix never leaves a stray flag in the command position (it did: "-E: not found").
as_root=()
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null 2>&1 || { echo "setup: not root and no sudo: install as root: ${missing[*]}" >&2; exit 1; }
  as_root=(sudo -E)
fi
echo "setup: installing ${#missing[@]} packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
"${as_root[@]}" apt-get update -qq
"${as_root[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "setup: done"
