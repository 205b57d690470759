#!/usr/bin/env bash
# One trajectory of a large bulk box through `vibropiston run` (issue 40): the same run on one
# thread (the sequential engine under the time schedule) and on K threads (K strips of
# domains), alternately RUNS times; prints each run's rate, the medians and their ratio, and
# whether every summary agrees with the first bit for bit (it must: only "perf" may differ).
#
#   bench/regions_run.sh [N [PHI [DURATION [RUNS [K]]]]]   (defaults 10^5, 0.1, 20, 5, 2)
#
# The rate is the run's own (collisions of transient and measurement over its wall time,
# start-up and reads included): what a user of `run --threads K` sees. BUSY=B in the
# environment keeps B busy loops running meanwhile (cores taken by other work).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
n=${1:-100000} phi=${2:-0.1} duration=${3:-20} runs=${4:-5} k=${5:-2}
bin="$root/build/app/vibropiston"
[ -x "$bin" ] || { echo "regions_run.sh: build first (cmake --build build)" >&2; exit 2; }
side=$(python3 -c "import math; print(repr(math.sqrt($n * math.pi / 4 / $phi)))")
tmp=$(mktemp -d)
busy=()
trap 'for p in "${busy[@]}"; do kill "$p" 2>/dev/null || true; done; rm -rf "$tmp"' EXIT
for _ in $(seq 1 "${BUSY:-0}"); do
  (while :; do :; done) &
  busy+=($!)
done
: > "$tmp/samples"
for r in $(seq 1 "$runs"); do
  for threads in 1 "$k"; do
    "$bin" run --scene bulk_phi0.1 --set n="$n" --set width="$side" --set height="$side" --set trajectories=1 \
      --set transient=1 --set duration="$duration" --threads "$threads" --quiet --out "$tmp/out_${r}_$threads" \
      --force > /dev/null
    echo "$threads $r $tmp/out_${r}_$threads/summary.json" >> "$tmp/samples"
  done
done
python3 - "$tmp/samples" "$n" "$phi" "$k" <<'PY'
import json, statistics, sys
path, n, phi, k = sys.argv[1:5]
rows = [line.split() for line in open(path)]
rates, same, first = {}, True, None
for threads, run, summary in rows:
    s = json.load(open(summary))
    rate = s.pop("perf")["collisions_per_second"]
    rates.setdefault(threads, []).append(rate)
    print(f"run {run}, {threads} thread(s): {rate / 1e6:.4f} M collisions/s")
    first = first or s
    same = same and s == first
med = {t: statistics.median(v) for t, v in rates.items()}
print(f"N = {n}, phi = {phi}: 1 thread {med['1'] / 1e6:.4f}, {k} threads {med[k] / 1e6:.4f} M collisions/s "
      f"(medians of {len(rates['1'])}); ratio {med[k] / med['1']:.3f}; summaries identical: {'yes' if same else 'NO'}")
sys.exit(0 if same else 1)
PY
