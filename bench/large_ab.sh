#!/usr/bin/env bash
# Two engines on one large bulk box, in one script (issue 28: layout changes must leave the
# trajectory bit-identical and should make it faster): compiles bench/large_ab.cpp against
# BASE's core/engine (a worktree) and against this checkout's, with the project's flags, then
# runs them alternately RUNS times on N disks at packing fraction PHI (WARM collisions per
# particle, then MEASURE timed) and prints each side's median rate, the ratio, start-up and
# memory per disk, and whether the state hashes agree (they must, run for run).
#
#   bench/large_ab.sh BASE [N [PHI [RUNS [WARM [MEASURE]]]]]   (defaults 10^6, 0.1, 5, 2, 1)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
base=${1:?give a base revision}
n=${2:-1000000} phi=${3:-0.1} runs=${4:-5} warm=${5:-2} measure=${6:-1}
tmp=$(mktemp -d)
trap 'git -C "$root" worktree remove --force "$tmp/base" >/dev/null 2>&1 || true; rm -rf "$tmp"' EXIT
git -C "$root" worktree add --detach "$tmp/base" "$base" > /dev/null 2>&1 ||
  { echo "large_ab.sh: unknown revision '$base'" >&2; exit 2; }
flags=(-O3 -DNDEBUG -std=c++17 -ffp-contract=off -fno-math-errno)
compile() {  # compile TREE OUT
  local objs=()
  for f in "$1"/core/engine/*.cpp; do
    g++ "${flags[@]}" -I"$1" -c "$f" -o "$tmp/$(basename "$2").$(basename "$f" .cpp).o"
    objs+=("$tmp/$(basename "$2").$(basename "$f" .cpp).o")
  done
  # (this checkout's driver and its bench/bulk_box.hpp; the tree's own core/ headers first)
  g++ "${flags[@]}" -I"$1" -I"$root" "$root/bench/large_ab.cpp" "${objs[@]}" -o "$2"
}
compile "$tmp/base" "$tmp/base_bin"
compile "$root" "$tmp/new_bin"
: > "$tmp/samples"
for r in $(seq 1 "$runs"); do
  for side in base new; do
    echo "$side $("$tmp/${side}_bin" "$n" "$phi" "$warm" "$measure")" >> "$tmp/samples"
  done
done
python3 - "$tmp/samples" "$base" "$n" "$phi" <<'PY'
import statistics, sys
path, base, n, phi = sys.argv[1:5]
rows = [line.split() for line in open(path)]
side = {s: [r for r in rows if r[0] == s] for s in ("base", "new")}
med = {s: statistics.median(float(r[1]) for r in side[s]) for s in side}
for s in ("base", "new"):
    rates = " ".join(f"{float(r[1]) / 1e6:.4f}" for r in side[s])
    print(f"{s:4s} ({base if s == 'base' else 'this checkout'}): median {med[s] / 1e6:.4f} M collisions/s "
          f"(runs {rates}), start-up {statistics.median(float(r[2]) for r in side[s]):.2f} s, "
          f"{float(side[s][0][3]):.0f} bytes/disk")
print(f"N = {n}, phi = {phi}: new / base = {med['new'] / med['base']:.3f}")
hashes = {r[4] for r in rows}
print("state hashes agree: " + ("yes, " + hashes.pop() if len(hashes) == 1 else "NO: " + " ".join(sorted(hashes))))
sys.exit(0 if len(hashes) <= 1 else 1)
PY
