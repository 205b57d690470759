#!/usr/bin/env bash
# Runs `vibropiston run ARGS...` REPEAT times (default 5) and prints the median of the perf
# fields of summary.json. Usage: bench/run_medians.sh [-n REPEAT] [vibropiston run args...]
# Writes one CSV row per repeat to bench/results/run_medians.csv (appends).
set -euo pipefail
cd "$(dirname "$0")/.."
repeat=5
if [ "${1:-}" = "-n" ]; then repeat=$2; shift 2; fi
bin=${VIBROPISTON:-build/app/vibropiston}
mkdir -p bench/results
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for k in $(seq 1 "$repeat"); do
  "$bin" run --quiet --out "$tmp/$k" "$@" > /dev/null
done
python3 - "$tmp" "$repeat" "$*" <<'PY'
import json, statistics, sys, os, platform
tmp, repeat, args = sys.argv[1], int(sys.argv[2]), sys.argv[3]
rows = [json.load(open(os.path.join(tmp, str(k), "summary.json")))["perf"] for k in range(1, repeat + 1)]
with open("bench/results/run_medians.csv", "a") as f:
    for r in rows:
        f.write(f'"{args}",{r["wall_seconds"]:.3f},{r["cpu_seconds"]:.3f},{r["collisions_per_second"]:.0f},{r["events_per_second"]:.0f}\n')
med = {k: statistics.median(r[k] for r in rows) for k in rows[0]}
print(f"run {args}: medians of {repeat}: wall {med['wall_seconds']:.2f} s, cpu {med['cpu_seconds']:.2f} s, "
      f"{med['collisions_per_second']/1e6:.3f} M collisions/s, {med['events_per_second']/1e6:.3f} M events/s "
      f"(range {min(r['collisions_per_second'] for r in rows)/1e6:.3f}..{max(r['collisions_per_second'] for r in rows)/1e6:.3f})")
PY
