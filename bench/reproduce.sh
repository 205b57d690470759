#!/usr/bin/env bash
# Regenerates every figure/table of MODEL.md section 3 (and the equilibrium check): sweeps
# each plan of assets/plans/ with one profile, then analyzes them all into one report.
# Usage: bench/reproduce.sh [PROFILE (smoke|quick|paper), default quick] [OUT, default sweeps/PROFILE]
# Resumable: rerunning skips finished points. Output: OUT/report/report.md, CSVs and PNGs.
set -euo pipefail
cd "$(dirname "$0")/.."
profile=${1:-quick}
out=${2:-sweeps/$profile}
bin=${VIBROPISTON:-build/app/vibropiston}
dirs=()
start=$(date +%s)
for plan in assets/plans/*.toml; do
  name=$(basename "$plan" .toml)
  "$bin" sweep "$plan" --profile "$profile" --out "$out/$name" ${QUIET:+--quiet}
  dirs+=("$out/$name")
done
"$bin" analyze "${dirs[@]}" --out "$out/report" --quiet
echo "all plans ($profile) in $(( $(date +%s) - start )) s; report: $out/report/report.md"
