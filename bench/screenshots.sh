#!/usr/bin/env bash
# The README's pictures (docs/images/*.png), made from this checkout's build, so that they
# cannot show an older program: two movie stills, the desktop viewer under its own Xvfb, and
# the page in headless Chromium.
#   bench/screenshots.sh [BUILD_DIR]   (default build; needs Xvfb, and the page built for web.png)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
bin=$build/app/vibropiston
tmp=$(mktemp -d)
xvfb=""
trap '[ -n "$xvfb" ] && kill "$xvfb" 2>/dev/null; rm -rf "$tmp"' EXIT
out=docs/images
# movies: frame 119 of the dense preset, frame 105 of the research's first figure
"$bin" render --scene assets/scenes/movie_dense.toml --duration 4 --frames "$tmp/dense" --quiet > /dev/null
cp "$tmp/dense/frame_000119.png" "$out/movie_dense.png"
"$bin" render --scene assets/scenes/movie_fig1.toml --panels mass_ratio=30,75,150 --duration 3.6 \
  --frames "$tmp/fig1" --quiet > /dev/null
cp "$tmp/fig1/frame_000105.png" "$out/movie_fig1.png"
# the viewer: the default scene after 20 s of frames at 1280x720
. tests/gui/xvfb.sh
start_xvfb 700
printf 'at 1200 screenshot %s\nat 1201 quit\n' "$tmp/viewer.png" > "$tmp/script.txt"
"$bin" view --size 1280x720 --script "$tmp/script.txt" --exit-after-frames 1300 > "$tmp/viewer.log" 2>&1 ||
  { cat "$tmp/viewer.log"; exit 1; }
cp "$tmp/viewer.png" "$out/viewer.png"
# the page, 30 s after it opened (the density profile averaged by then); at a projector's
# 1024x768 and a phone's 390x844 (the whole page); a lesson's step with its answer shown; the
# embedded page at 640x480 and a worksheet
if [ -f "$build/web/site/vibropiston.wasm" ]; then
  node bench/web_screenshot.mjs "$build/web/site" "$out/web.png" 30
  node bench/web_screenshot.mjs "$build/web/site" "$out/web_projector.png" 30 1024x768
  node bench/web_screenshot.mjs "$build/web/site" "$out/web_phone.png" 30 390x844
  node bench/web_screenshot.mjs "$build/web/site" "$out/web_lesson.png" 40 1280x800 '?lesson=1'
  node bench/web_screenshot.mjs "$build/web/site" "$out/web_equilibrium.png" 40 1280x900 '?preset=equilibrium&speed=400&view=stretched'
  # embedded in a course page's iframe, and a lesson's worksheet (issue 39)
  node bench/web_screenshot.mjs "$build/web/site" "$out/web_embed.png" 20 640x480 '?embed=1'
  node bench/web_screenshot.mjs "$build/web/site" "$out/web_worksheet.png" 5 1280x900 '?lesson=2&print=1'
  # in Spanish (issue 39): the page with a lesson running, the phone, the embedded page, a worksheet
  node bench/web_screenshot.mjs "$build/web/site" "$out/web_es.png" 40 1280x800 '?lang=es&lesson=1'
  node bench/web_screenshot.mjs "$build/web/site" "$out/web_es_phone.png" 30 390x844 '?lang=es'
  node bench/web_screenshot.mjs "$build/web/site" "$out/web_es_embed.png" 20 640x480 '?lang=es&embed=1&lesson=2'
  node bench/web_screenshot.mjs "$build/web/site" "$out/web_es_worksheet.png" 5 1280x900 '?lang=es&lesson=2&print=1'
else
  echo "screenshots: the page is not built ($build/web/site): web.png left as it is" >&2
fi
ls -la "$out"
