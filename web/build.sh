#!/usr/bin/env bash
# Builds the browser demo into one folder of static files (default build-web/site):
#   web/build.sh [BUILD_DIR]
# then serve it, e.g. python3 -m http.server -d build-web/site 8000, and open
# http://127.0.0.1:8000/. Needs Debian's emscripten and web/node_modules (.ci/install-deps).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$root/build-web}"
# Debian's emscripten runs its JavaScript optimiser with the system's node, which finds
# acorn and friends only through NODE_PATH.
export NODE_PATH="${NODE_PATH:-/usr/share/nodejs}"
command -v emcmake >/dev/null || { echo "web/build.sh: emscripten is not installed (apt-get install emscripten)" >&2; exit 2; }
emcmake cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release ${VIBROPISTON_WERROR:+-DVIBROPISTON_WERROR=ON} >/dev/null
# (its own make, not a job of a calling make: the native build runs it as a custom command)
env -u MAKEFLAGS -u MFLAGS -u MAKELEVEL cmake --build "$build" -j"$(nproc)"
echo "web/build.sh: the page is in $build/site (serve it: python3 -m http.server -d $build/site 8000)"
