#!/usr/bin/env bash
# Engine speed of two revisions side by side, in one script: builds the throughput benchmark
# of each (this checkout's bench/throughput.cpp against each revision's core/, so both measure
# the same thing), then runs them alternately, one repeat at a time, and reports medians and
# the ratio per benchmark group. Alternating keeps a noisy machine's drifts out of the ratio.
#
#   bench/compare_revisions.sh [-n RUNS] [-g "bulk piston"] BASE [NEW]
#
# BASE, NEW: git revisions (NEW defaults to the working tree as it is). Groups: bulk, piston,
# growth, threads (as `vibropiston_bench_throughput --only`; --quick sizes). Writes
# bench/results/compare_revisions.csv.
set -euo pipefail
cd "$(dirname "$0")/.."
runs=5
groups="bulk piston"
while [ $# -gt 0 ]; do
  case "$1" in
    -n) runs=$2; shift 2 ;;
    -g) groups=$2; shift 2 ;;
    -h|--help) sed -n 2,12p "$0"; exit 0 ;;
    *) break ;;
  esac
done
[ $# -ge 1 ] || { echo "compare_revisions.sh: give a base revision (e.g. HEAD~3)" >&2; exit 2; }
base=$1
new=${2:-}
tmp=$(mktemp -d)
trap 'git worktree remove --force "$tmp/base" >/dev/null 2>&1 || true;
      [ -n "$new" ] && git worktree remove --force "$tmp/new" >/dev/null 2>&1 || true; rm -rf "$tmp"' EXIT

build() {  # build DIR: the throughput benchmark of the tree in DIR, with this checkout's bench source
  # (or, where this checkout's source does not build against an older tree's headers, e.g. one
  # from before core/ had its layers, that tree's own: the same benchmarks, other includes)
  cp bench/throughput.cpp "$1/bench/throughput.cpp"
  cp bench/bulk_box.hpp "$1/bench/bulk_box.hpp"
  cmake -S "$1" -B "$1/build" -DCMAKE_BUILD_TYPE=Release -DVIBROPISTON_BUILD_RENDER=OFF > "$tmp/cmake.log" 2>&1
  if ! cmake --build "$1/build" -j2 --target vibropiston_bench_throughput > "$tmp/build.log" 2>&1; then
    git -C "$1" checkout -- bench/throughput.cpp
    echo "compare_revisions.sh: $(basename "$1") uses its own bench/throughput.cpp (this checkout's does not build there)" >&2
    cmake --build "$1/build" -j2 --target vibropiston_bench_throughput > "$tmp/build.log" 2>&1 ||
      { cat "$tmp/build.log" >&2; exit 1; }
  fi
}
git worktree add --detach "$tmp/base" "$base" > /dev/null 2>&1 || { echo "compare_revisions.sh: unknown revision '$base'" >&2; exit 2; }
build "$tmp/base"
bin_base=$tmp/base/build/bench/vibropiston_bench_throughput
if [ -n "$new" ]; then
  git worktree add --detach "$tmp/new" "$new" > /dev/null 2>&1 || { echo "compare_revisions.sh: unknown revision '$new'" >&2; exit 2; }
  build "$tmp/new"
  bin_new=$tmp/new/build/bench/vibropiston_bench_throughput
else
  cmake -S . -B "$tmp/wt" -DCMAKE_BUILD_TYPE=Release -DVIBROPISTON_BUILD_RENDER=OFF > "$tmp/cmake.log" 2>&1
  cmake --build "$tmp/wt" -j2 --target vibropiston_bench_throughput > "$tmp/build.log" 2>&1 ||
    { cat "$tmp/build.log" >&2; exit 1; }
  bin_new=$tmp/wt/bench/vibropiston_bench_throughput
fi

: > "$tmp/samples"
for r in $(seq 1 "$runs"); do
  for g in $groups; do
    for side in base new; do
      bin=$bin_base; [ $side = new ] && bin=$bin_new
      "$bin" --repeat 1 --quick --only "$g" --out "$tmp/t.csv" > "$tmp/out.txt"
      # one line per measurement: group, side, name, collisions/s
      python3 - "$g" "$side" "$tmp/t.csv" >> "$tmp/samples" <<'PY'
import csv, sys
g, side, path = sys.argv[1:4]
for row in csv.DictReader(open(path)):
    print(f'{g}\t{side}\t{row["benchmark"]} N={row["n"]} threads={row["threads"]}\t{row["collisions_per_second"]}')
PY
    done
  done
  echo "run $r of $runs done" >&2
done
mkdir -p bench/results
python3 - "$tmp/samples" "$base" "${new:-working tree}" "$runs" <<'PY'
import statistics, sys
path, base, new, runs = sys.argv[1:5]
data = {}
for line in open(path):
    g, side, name, v = line.rstrip("\n").split("\t")
    data.setdefault(name, {"base": [], "new": []})[side].append(float(v))
print(f"base {base} vs new {new}, medians of {runs} alternating runs (M disk-disk collisions/s)")
print(f"{'benchmark':44s} {'base':>8s} {'new':>8s} {'ratio':>6s}")
with open("bench/results/compare_revisions.csv", "w") as f:
    f.write("benchmark,base,new,runs,base_median,new_median,ratio\n")
    for name, d in data.items():
        b, n = statistics.median(d["base"]), statistics.median(d["new"])
        print(f"{name:44s} {b / 1e6:8.3f} {n / 1e6:8.3f} {n / b:6.2f}")
        f.write(f'"{name}",{base},{new},{runs},{b},{n},{n / b}\n')
PY
