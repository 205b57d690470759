#!/usr/bin/env bash
# ctest's entry for the page's test: skips (77) when the page, Chromium or the npm driver is absent.
# SITE is the product page (it must hold no test hook); the test serves SITE-test, the same page
# with the test build of the module (tests/web/demo_test_hooks.cpp).
set -euo pipefail
site="${1:-}" tool="${2:-}" render_tool="${3:-}"
here="$(cd "$(dirname "$0")" && pwd)"
if [ -z "$site" ] || [ ! -f "$site/vibropiston.wasm" ]; then echo "SKIP: the page is not built (needs emscripten: web/build.sh)"; exit 77; fi
command -v chromium >/dev/null || { echo "SKIP: no chromium"; exit 77; }
[ -d "$here/../../web/node_modules/puppeteer-core" ] || { echo "SKIP: web/node_modules lacks puppeteer-core (.ci/install-deps)"; exit 77; }
for hook in TestHooks load_state advance_state draw_state engine_rate; do
  if grep -q "$hook" "$site/vibropiston.wasm"; then echo "FAIL: the product page's module holds the test hook $hook"; exit 1; fi
done
grep -q TestHooks "$site-test/vibropiston.wasm" || { echo "FAIL: $site-test lacks the test build of the module"; exit 1; }
echo "ok - the product module holds no test hook; the test build has them"
exec node "$here/page_test.mjs" "$site-test" "$tool" $render_tool
