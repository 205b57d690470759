#!/usr/bin/env bash
# The settle profile (issues 26, 37): the sweeps that decide the research's derived
# conclusions, the equilibrium check and the measurements of the errors themselves, into
# bench/results/settle/PLAN (tracked: each finished point's summary.json and the plan record,
# which is what analyze reads). A plan is looked up in assets/plans/ (the research's figures),
# then bench/plans/ (the independent derivative, the equilibrium coverage). Resumable: finished
# points are skipped, an interrupted one continues from its checkpoint, and a grid made denser
# keeps its finished points. `--dry-run` prints each plan's predicted CPU time (it runs the
# pilots) into bench/results/settle/PLAN.dry-run.txt instead.
# Issue 26's grids (fig9 at alpha_P 0.99 with 5 masses, fig10 at alpha 0.95) are kept in
# bench/results/settle_issue26/.
# Usage: bench/settle.sh [--threads K] [--dry-run] [PLAN...]   (default: every plan below)
# Then: vibropiston analyze bench/results/settle/* --out sweeps/settle-report
set -euo pipefail
cd "$(dirname "$0")/.."
threads=1
dry=""
while [ $# -gt 0 ]; do
  case "$1" in
    --threads) threads=$2; shift 2 ;;
    --dry-run) dry=1; shift ;;
    *) break ;;
  esac
done
plans=("$@")
[ ${#plans[@]} -gt 0 ] ||
  plans=(equilibrium_coverage derivative_check fig10_kappa fig8_Teff equilibrium_fdt fig9_plateau)
bin=${VIBROPISTON:-build/app/vibropiston}
for plan in "${plans[@]}"; do
  file=assets/plans/$plan.toml
  [ -f "$file" ] || file=bench/plans/$plan.toml
  [ -f "$file" ] || { echo "settle.sh: no plan '$plan' in assets/plans/ or bench/plans/" >&2; exit 2; }
  if [ -n "$dry" ]; then
    mkdir -p bench/results/settle
    "$bin" sweep "$file" --profile settle --threads "$threads" --dry-run | tee "bench/results/settle/$plan.dry-run.txt"
  else
    "$bin" sweep "$file" --profile settle --threads "$threads" --quiet --out "bench/results/settle/$plan"
  fi
done
