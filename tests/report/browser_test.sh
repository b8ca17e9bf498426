#!/usr/bin/env bash
# tests/report/browser_test.sh — the batch report in a real browser (ctest report.browser): renders
# frames 1-4 of tests/farm/tiny.toml with frame 3 made to fail (a folder where its EXR goes), writes
# the report, opens it in headless Chromium (Debian's `chromium`, scripts/packages.txt), keeps a
# screenshot as build/tests/report/report.png and checks the DOM dump for the summary numbers, the
# failed frame with its error and every frame's tile (a thumbnail image for each rendered frame).
# Usage: browser_test.sh MD3RENDER SOURCE_DIR WORK_DIR. Exit 77 (skipped) without chromium.
set -uo pipefail
exe="$1"; src="$2"; work="$3"
browser="$(command -v chromium || command -v chromium-browser || true)"
if [ -z "$browser" ]; then
  echo "SKIPPED: chromium is not installed (scripts/setup.sh installs it from scripts/packages.txt)"
  exit 77
fi
die() { echo "FAIL: $*" >&2; exit 1; }
rm -rf "$work" && mkdir -p "$work/out/t.0003.exr" || die "cannot make $work"
"$exe" render "$src/tests/farm/tiny.toml" --res 32x24 --spp 1 --frames 1-4 --no-report --out "$work/out/t.####.exr" \
  >"$work/render.log" 2>&1
[ $? -eq 1 ] || die "the batch should fail at frame 3 (exit 1): $(cat "$work/render.log")"
"$exe" report "$work/out/t.####.exr" --out "$work/report.html" || die "report failed"
flags=(--headless --disable-gpu --no-sandbox --no-first-run --disable-extensions "--user-data-dir=$work/profile")
"$browser" "${flags[@]}" --dump-dom "file://$work/report.html" >"$work/dom.html" 2>"$work/chromium.log" \
  || die "chromium --dump-dom failed: $(tail -5 "$work/chromium.log")"
"$browser" "${flags[@]}" --window-size=1280,2400 "--screenshot=$work/report.png" "file://$work/report.html" \
  >>"$work/chromium.log" 2>&1 || die "chromium --screenshot failed: $(tail -5 "$work/chromium.log")"
[ -s "$work/report.png" ] || die "no screenshot"
dom="$(cat "$work/dom.html")"
need() { grep -qF -- "$1" <<<"$dom" || die "the DOM has no $1"; }
need '<td id="requested">4</td>'
need '<td id="rendered">2</td>'
need '<td id="failed"><span class="bad">1</span></td>'
need '<td id="missing">1</td>'
need '<li id="failure-3">frame 3 (exit 1)'
error="$(grep -o 'frame 3 FAILED: .*' "$work/render.log" | head -1 | sed 's/^frame 3 FAILED: //')"
[ -n "$error" ] || die "the render log names no error for frame 3"
need '<figure class="frame failed" id="frame-3">'
need '<figure class="frame missing" id="frame-4">'
for f in 1 2; do
  grep -qE "<figure class=\"frame rendered\" id=\"frame-$f\"><a href=\"out/t.000$f.png\"><img class=\"thumb\" src=\"data:image/png;base64,[A-Za-z0-9+/=]+\"" \
    <<<"$dom" || die "frame $f has no embedded thumbnail linking to its PNG"
done
n="$(grep -o '<img class="thumb"' <<<"$dom" | wc -l)"
[ "$n" -eq 2 ] || die "expected 2 thumbnails (frames 1 and 2), the DOM has $n"
echo "ok: report DOM checked, screenshot $work/report.png"
