#!/usr/bin/env bash
# Regenerates every figure/table of MODEL.md section 3 (and the equilibrium check): sweeps
# each plan of assets/plans/ with one profile, then analyzes them all into one report.
# Usage: bench/reproduce.sh [PROFILE (smoke|quick|paper), default quick] [OUT, default sweeps/PROFILE]
# Resumable: rerunning skips finished points. Output: OUT/report/report.md, CSVs and PNGs;
# with the quick profile also docs/REPRODUCTION.md and docs/reproduction/ (NO_DOC=1 to skip).
set -euo pipefail
cd "$(dirname "$0")/.."
profile=${1:-quick}
out=${2:-sweeps/$profile}
bin=${VIBROPISTON:-build/app/vibropiston}
dirs=()
start=$(date +%s)
# In the order of the research's figures (the plans' `figure` keys; the equilibrium check last).
plans=$(for plan in assets/plans/*.toml; do
  key=$(sed -n 's/^figure = "\(.*\)"/\1/p' "$plan")
  echo "$([ "$key" = fdt ] && echo 99 || echo "$key") $plan"
done | sort -n | cut -d' ' -f2)
for plan in $plans; do
  name=$(basename "$plan" .toml)
  "$bin" sweep "$plan" --profile "$profile" --out "$out/$name" ${QUIET:+--quiet}
  dirs+=("$out/$name")
done
"$bin" analyze "${dirs[@]}" --out "$out/report" --quiet
seconds=$(( $(date +%s) - start ))
echo "all plans ($profile) in $seconds s; report: $out/report/report.md"
# The quick profile's report is the repository's docs/REPRODUCTION.md (NO_DOC=1: leave it).
if [ "$profile" = quick ] && [ -z "${NO_DOC:-}" ]; then bench/write_reproduction.sh "$out/report" "$profile" "$seconds"; fi
