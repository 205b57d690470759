#!/usr/bin/env bash
# ctest's entry for the lessons in the page (tests/web/lessons_test.mjs): skips (77) when the
# page, Chromium or the npm driver is absent. Usage: run_lessons.sh SITE [LESSON...]
set -euo pipefail
site="${1:-}"
shift || true
here="$(cd "$(dirname "$0")" && pwd)"
if [ -z "$site" ] || [ ! -f "$site/vibropiston.wasm" ]; then echo "SKIP: the page is not built (needs emscripten: web/build.sh)"; exit 77; fi
command -v chromium >/dev/null || { echo "SKIP: no chromium"; exit 77; }
[ -d "$here/../../web/node_modules/puppeteer-core" ] || { echo "SKIP: web/node_modules lacks puppeteer-core (.ci/install-deps)"; exit 77; }
exec node "$here/lessons_test.mjs" "$site" "$@"
