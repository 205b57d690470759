#!/usr/bin/env bash
# The settle profile's report (issue 37): analyzes the research's plans of bench/results/settle/
# into bench/results/settle_report/ (report.md, analysis.json, the CSVs and gnuplot scripts are
# tracked; the PNGs go to docs/reproduction/ through bench/write_reproduction.sh). Run it after
# each batch of finished points, then
#   SETTLE_REPORT=bench/results/settle_report bench/reproduce.sh quick
# to rewrite docs/REPRODUCTION.md with the settle sections.
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${VIBROPISTON:-build/app/vibropiston}
out=bench/results/settle_report
dirs=()
for plan in fig8_Teff fig9_plateau fig10_kappa equilibrium_fdt; do
  [ -f "bench/results/settle/$plan/plan.json" ] && dirs+=("bench/results/settle/$plan")
done
[ ${#dirs[@]} -gt 0 ] || { echo "settle_report.sh: no settle sweep in bench/results/settle/" >&2; exit 2; }
"$bin" analyze "${dirs[@]}" --out "$out" --quiet
echo "settle report: $out/report.md"
