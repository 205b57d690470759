#!/usr/bin/env bash
# Every user-visible output of two builds, compared byte for byte: `run --out` of four scenes
# (the default shortened, the bulk box, a 20-column wide column, the thermal wall), `render
# --frames` of 30 frames, and `sweep` + `analyze` of one plan's smoke profile. Only the
# `perf` fields of JSON files, the stdout lines that report timings and the output folder's
# name may differ. For a change meant to keep behaviour (a refactoring), every line must read
# "identical". For a change meant to add fields or change printed rounding, each DIFFERENT
# file says what differs: a JSON file its added, removed and changed fields (by path), a CSV
# its added and removed columns and the common ones whose values differ, a text file how many
# lines differ and the first of them.
#
#   bench/compare_outputs.sh [BASE [NEW]]
#
# BASE, NEW: a git revision (built in a temporary worktree) or the path of a built
# `vibropiston` binary. BASE defaults to 8d8d61e (before the restructuring, issue 9), NEW to
# this checkout's build/app/vibropiston (built first). Exit code 1 if anything differs.
set -euo pipefail
cd "$(dirname "$0")/.."
base=${1:-8d8d61e}
new=${2:-}
tmp=$(mktemp -d)
trap 'for w in "$tmp"/tree_*; do [ -d "$w" ] && git worktree remove --force "$w" >/dev/null 2>&1; done; rm -rf "$tmp"' EXIT

binary_of() {  # binary_of REV_OR_PATH NAME: prints the path of a vibropiston binary
  if [ -x "$1" ] && [ ! -d "$1" ]; then echo "$1"; return; fi
  local tree=$tmp/tree_$2
  git worktree add --detach "$tree" "$1" > /dev/null 2>&1 || { echo "compare_outputs.sh: '$1' is neither a binary nor a revision" >&2; exit 2; }
  cmake -S "$tree" -B "$tree/build" -DCMAKE_BUILD_TYPE=Release -DVIBROPISTON_BUILD_TESTS=OFF > "$tmp/cmake_$2.log" 2>&1
  cmake --build "$tree/build" -j"$(nproc)" --target vibropiston > "$tmp/build_$2.log" 2>&1 ||
    { cat "$tmp/build_$2.log" >&2; exit 1; }
  echo "$tree/build/app/vibropiston"
}
bin_base=$(binary_of "$base" base)
if [ -n "$new" ]; then
  bin_new=$(binary_of "$new" new)
else
  cmake --build build -j"$(nproc)" --target vibropiston > "$tmp/build_new.log" 2>&1 || { cat "$tmp/build_new.log" >&2; exit 1; }
  bin_new=build/app/vibropiston
fi

produce() {  # produce BINARY DIR: every output into DIR
  local bin=$1 out=$2
  mkdir -p "$out"
  "$bin" run --quiet --threads 2 --set duration=2000 --out "$out/default" > "$out/default.txt"
  "$bin" run --quiet --threads 2 --scene assets/scenes/bulk_phi0.1.toml --set duration=40 --out "$out/bulk" > "$out/bulk.txt"
  "$bin" run --quiet --threads 2 --set n=8400 --set width=1400 --set transient=100 --set duration=150 \
    --set trajectories=2 --out "$out/wide" > "$out/wide.txt"
  "$bin" run --quiet --threads 2 --scene assets/scenes/equilibrium.toml --set duration=3000 --out "$out/thermal" > "$out/thermal.txt"
  if "$bin" render --help > /dev/null 2>&1; then
    "$bin" render --quiet --threads 2 --scene assets/scenes/movie_fig1.toml --frames "$out/frames" --size 320x180 \
      --fps 30 --duration 1 > /dev/null
  fi
  "$bin" sweep assets/plans/fig5_sigma_over_L.toml --profile smoke --quiet --threads 2 --out "$out/sweep" > "$out/sweep.txt"
  "$bin" analyze "$out/sweep" --out "$out/analysis" --quiet > "$out/analyze.txt"
}
echo "base: $bin_base" >&2
produce "$bin_base" "$tmp/base"
echo "new:  $bin_new" >&2
produce "$bin_new" "$tmp/new"

python3 - "$tmp/base" "$tmp/new" <<'PY'
import difflib, json, os, re, sys
base, new = sys.argv[1:3]
timing = re.compile(r"collisions/s|events in .* s \(|cpu_seconds|wall_seconds|elapsed|CPU time|CPU-seconds")
def strip_perf(x):
    if isinstance(x, dict):
        return {k: strip_perf(v) for k, v in x.items() if k != "perf"}
    if isinstance(x, list):
        return [strip_perf(v) for v in x]
    return x
def content(path, root):
    data = open(path, "rb").read().replace(root.encode(), b"OUT")  # each side writes into its own folder
    if path.endswith(".json"):
        return json.dumps(strip_perf(json.loads(data)), sort_keys=True).encode()
    if path.endswith(".txt") or path.endswith(".md"):
        return b"\n".join(l for l in data.split(b"\n") if not timing.search(l.decode("utf-8", "replace")))
    return data
def files(root):
    return sorted(os.path.relpath(os.path.join(d, f), root) for d, _, fs in os.walk(root) for f in fs)
def paths(x, prefix=""):
    if isinstance(x, dict):
        out = {}
        for k, v in x.items(): out.update(paths(v, f"{prefix}.{k}" if prefix else k))
        return out
    if isinstance(x, list) and x and all(isinstance(v, dict) for v in x):
        out = {}
        for i, v in enumerate(x): out.update(paths(v, f"{prefix}[{i}]"))
        return out
    return {prefix: x}
def fields(path_b, path_n):  # what differs between two files, in a few lines
    if path_b.endswith(".json"):
        a, b = (paths(strip_perf(json.load(open(p)))) for p in (path_b, path_n))
        added = sorted(set(b) - set(a)); removed = sorted(set(a) - set(b))
        changed = sorted(k for k in set(a) & set(b) if a[k] != b[k])
        def show(names): return ", ".join(names[:6]) + (f" (+{len(names) - 6} more)" if len(names) > 6 else "")
        out = []
        if added: out.append(f"added {len(added)}: {show(added)}")
        if removed: out.append(f"removed {len(removed)}: {show(removed)}")
        if changed: out.append(f"changed {len(changed)}: {show(changed)}")
        return out
    if path_b.endswith(".csv"):
        ra, rb = ([l.split(",") for l in open(p).read().splitlines()] for p in (path_b, path_n))
        ha, hb = ra[0], rb[0]
        out = []
        if set(hb) - set(ha): out.append("columns added: " + ", ".join(c for c in hb if c not in ha))
        if set(ha) - set(hb): out.append("columns removed: " + ", ".join(c for c in ha if c not in hb))
        if len(ra) != len(rb): out.append(f"rows {len(ra) - 1} -> {len(rb) - 1}")
        else:
            diff = [c for c in ha if c in hb and any(x[ha.index(c)] != y[hb.index(c)] for x, y in zip(ra[1:], rb[1:]))]
            if diff: out.append("values differ in: " + ", ".join(diff))
        return out
    la, lb = ([l for l in open(p, errors="replace").read().splitlines() if not timing.search(l)] for p in (path_b, path_n))
    gone = [l for l in difflib.ndiff(la, lb) if l.startswith("- ")]
    came = [l for l in difflib.ndiff(la, lb) if l.startswith("+ ")]
    out = [f"{len(gone)} lines only in base, {len(came)} only in new"]
    if gone: out.append(f"first in base: {gone[0][2:].strip()!r}")
    if came: out.append(f"first in new:  {came[0][2:].strip()!r}")
    return out
fb, fn = files(base), files(new)
bad = 0
for f in sorted(set(fb) | set(fn)):
    if f not in fb or f not in fn:
        print(f"{f:60s} only in {'new' if f in fn else 'base'}"); bad += 1; continue
    same = content(os.path.join(base, f), base) == content(os.path.join(new, f), new)
    if not same: bad += 1
    if not same or not f.startswith("frames/"):
        print(f"{f:60s} {'identical' if same else 'DIFFERENT'}")
    if not same and not f.endswith(".png"):
        try:
            for line in fields(os.path.join(base, f), os.path.join(new, f)): print(f"    {line}")
        except Exception as e:  # (a file that does not parse: say so, do not stop the comparison)
            print(f"    (cannot compare fields: {e})")
frames = [f for f in fb if f.startswith("frames/")]
if frames: print(f"frames/ ({len(frames)} PNGs){'':36s} {'identical' if all(content(os.path.join(base, f), base) == content(os.path.join(new, f), new) for f in frames) else 'DIFFERENT'}")
print(f"{len(set(fb) | set(fn))} files compared, {bad} different")
sys.exit(1 if bad else 0)
PY
