#!/usr/bin/env bash
# `cmake --install` of the Python package, into scratch prefixes: the files land where Debian's
# python3 looks for packages of that prefix, and the installed package imports and runs from
# there, with no PYTHONPATH.
#   install_test.sh BUILD_DIR PYTHON INSTALL_DIR
set -euo pipefail
build=$1 python=$2 rel=$3
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
unset PYTHONPATH

# 1. a package manager's staging: DESTDIR + /usr/local, the prefix Debian's python3 searches
DESTDIR="$scratch/stage" cmake --install "$build" --prefix /usr/local --component python > /dev/null
staged="$scratch/stage/usr/local/$rel/vibropiston"
[ -f "$staged/__init__.py" ] && ls "$staged"/_vibropiston*.so > /dev/null ||
  { echo "FAIL: nothing installed in $staged"; exit 1; }
"$python" -c "import sys; assert '/usr/local/$rel' in sys.path, sys.path" ||
  { echo "FAIL: /usr/local/$rel is not on $python's sys.path"; exit 1; }
echo "ok - DESTDIR install: $staged, a directory on $python's sys.path"

# 2. a prefix of one's own: the site directory Debian's python3 gives that prefix, then import
prefix="$scratch/prefix"
cmake --install "$build" --prefix "$prefix" --component python > /dev/null
cd "$scratch"  # (not the source tree: the import must find the installed copy)
"$python" - "$prefix" <<'PY'
import site, sys
prefix = sys.argv[1]
dirs = site.getsitepackages([prefix])  # the directories Debian's python3 uses for a prefix
for d in dirs:
    site.addsitedir(d)
import vibropiston as vp
assert vp.__file__.startswith(prefix), vp.__file__
r = vp.run(vp.scene(n=40, width=10, transient=10, duration=20, trajectories=1), threads=1, progress=False)
assert r["complete"] is True and r["piston"]["L"]["value"] > 0, r.summary
print("ok - installed package imported from", vp.__file__, "and ran: L =", r["piston"]["L"]["value"])
PY
echo "2 passed, 0 failed"
