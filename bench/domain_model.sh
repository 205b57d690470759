#!/usr/bin/env bash
# The measured quantities of the region-by-region model (issue 40, docs/PERFORMANCE.md "Region by
# region"): bench/domain_model.cpp on the bulk box (packing fraction 0.1 and 0.3; N 10^4, 10^5,
# 10^6) and the wide columns (N/W = 6; N 4200 and 42000), into bench/results/domain_model.csv
# with the header lines (grid, cost per event, handoff) in bench/results/domain_model.txt.
#   bench/domain_model.sh [BUILD_DIR]   (default build; about 10 minutes on one core)
set -euo pipefail
cd "$(dirname "$0")/.."
tool=${1:-build}/bench/vibropiston_bench_domain_model
csv=bench/results/domain_model.csv txt=bench/results/domain_model.txt
: > "$txt"
echo "family,n,kx,kz,domains,boundary_share,events_per_sync,speedup_bound,idle_share,sync_events" > "$csv"
run() {
  "$tool" "$@" > "$csv.part"
  grep '^#' "$csv.part" >> "$txt"
  grep -v '^#' "$csv.part" | tail -n +2 >> "$csv"
  rm -f "$csv.part"
}
for phi in 0.1 0.3; do
  for n in 10000 100000 1000000; do run bulk "$n" "$phi" 10 2000000; done
done
run column 4200 700 300 2000000
run column 42000 7000 100 2000000
cat "$txt"
