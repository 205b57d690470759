#!/usr/bin/env bash
# The settle profile (issue 26): the sweeps that decide the research's three derived
# conclusions and the equilibrium check, into bench/results/settle/PLAN (tracked: each finished
# point's summary.json and the plan record, which is what analyze reads). Resumable: finished
# points are skipped, an interrupted one continues from its checkpoint. About 3 CPU-hours.
# Usage: bench/settle.sh [--threads K] [PLAN...]   (default: all four plans, cheapest first)
# Then: vibropiston analyze bench/results/settle/* --out sweeps/settle-report
set -euo pipefail
cd "$(dirname "$0")/.."
threads=1
if [ "${1:-}" = "--threads" ]; then threads=$2; shift 2; fi
plans=("$@")
[ ${#plans[@]} -gt 0 ] || plans=(fig10_kappa fig8_Teff equilibrium_fdt fig9_plateau)
bin=${VIBROPISTON:-build/app/vibropiston}
for plan in "${plans[@]}"; do
  "$bin" sweep "assets/plans/$plan.toml" --profile settle --threads "$threads" --quiet \
    --out "bench/results/settle/$plan"
done
