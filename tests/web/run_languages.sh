#!/usr/bin/env bash
# ctest's entry for the page's two languages (tests/web/language_test.mjs): skips (77) when the
# page, Chromium or the npm driver is absent. Usage: run_languages.sh SITE
set -euo pipefail
site="${1:-}"
here="$(cd "$(dirname "$0")" && pwd)"
if [ -z "$site" ] || [ ! -f "$site/vibropiston.wasm" ]; then echo "SKIP: the page is not built (needs emscripten: web/build.sh)"; exit 77; fi
command -v chromium >/dev/null || { echo "SKIP: no chromium"; exit 77; }
[ -d "$here/../../web/node_modules/puppeteer-core" ] || { echo "SKIP: web/node_modules lacks puppeteer-core (.ci/install-deps)"; exit 77; }
exec node "$here/language_test.mjs" "$site"
