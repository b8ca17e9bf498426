#!/usr/bin/env bash
# Quick-start command 1: set up, build (Release) and run the main job on the installed OpenArena
# data: summarise a character, export it posed as glTF, and (once the renderer is built) render
# the demo scene. Outputs go to out/.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/setup.sh"
"$root/scripts/build.sh" "$root/build"
exe="$root/build/renderer/cli/md3render"
mkdir -p "$root/out"
"$exe" info sergei
"$exe" export sergei --legs LEGS_RUN --torso TORSO_STAND --time 0.5 --out "$root/out/sergei-run.glb"
if "$exe" --help | grep -q "^  preview"; then
  "$exe" preview sergei --spp 32 --res 480x360 --out "$root/out/sergei-preview.exr"
fi
if "$exe" --help | grep -q "^  render"; then
  "$exe" render "$root/scenes/turntable.toml"
fi
echo "demo: outputs in $root/out/"
