#!/usr/bin/env bash
# ctest's entry for the single-file page in Firefox (tests/web/firefox_test.mjs), in an Xvfb of
# its own: skips (77) when the single file, Firefox, Xvfb or the npm driver is absent.
set -euo pipefail
single="${1:-}"
here="$(cd "$(dirname "$0")" && pwd)"
firefox="${FIREFOX:-/usr/bin/firefox-esr}"
if [ -z "$single" ] || [ ! -f "$single" ]; then echo "SKIP: the single file is not built (needs emscripten: web/build.sh)"; exit 77; fi
[ -x "$firefox" ] || { echo "SKIP: no Firefox at $firefox"; exit 77; }
command -v xvfb-run >/dev/null || { echo "SKIP: no xvfb-run"; exit 77; }
[ -d "$here/../../web/node_modules/puppeteer-core" ] || { echo "SKIP: web/node_modules lacks puppeteer-core (.ci/install-deps)"; exit 77; }
export FIREFOX="$firefox"
# a private profile and cache: nothing of the machine's Firefox is read or written
home="$(mktemp -d)"
trap 'rm -rf "$home"' EXIT
HOME="$home" exec xvfb-run -a -s "-screen 0 1280x1024x24" node "$here/firefox_test.mjs" "$single"
