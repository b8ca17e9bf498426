#!/usr/bin/env bash
# Quick-start command 1: set up, build (Release) and run the main job on the installed OpenArena
# data: summarise a character, export it posed as glTF, render a preview, then the 48-frame
# turntable demo (scenes/turntable.toml) and its contact sheet. Outputs go to out/.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/setup.sh"
"$root/scripts/build.sh" "$root/build"
exe="$root/build/renderer/cli/md3render"
mkdir -p "$root/out"
"$exe" info sergei
"$exe" export sergei --legs LEGS_RUN --torso TORSO_STAND --time 0.5 --out "$root/out/sergei-run.glb"
"$exe" preview sergei --legs LEGS_RUN --time 0.4 --spp 32 --res 480x360 --out "$root/out/sergei-preview.exr"
"$exe" render "$root/scenes/turntable.toml" --out "$root/out/turntable/turntable.####.exr"
"$exe" contact-sheet "$root/out/turntable/turntable.####.exr" --out "$root/out/turntable-sheet.png"
echo "demo: outputs in $root/out/ (turntable frames in out/turntable/, contact sheet out/turntable-sheet.png)"
