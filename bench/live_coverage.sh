#!/usr/bin/env bash
# Coverage of the live errors (bench/live_coverage.cpp) with L* and sigma*_Z's truth from a
# long run of the equilibrium preset's scene (4 trajectories of 10^5 collisions per particle;
# its errors some 10 times below the live ones), then 16 seeds of the live preset.
#   bench/live_coverage.sh [BUILD_DIR]   -> bench/results/live_coverage.txt
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$build/app/vibropiston" run --set wall=thermal --set wall_temperature=30 --set alpha=1 --set alpha_p=1 \
  --set duration=100000 --set trajectories=4 --out "$tmp/long" --quiet > /dev/null
read -r L S < <(python3 - "$tmp/long/summary.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
unit = d["params"]["wall_temperature"] / (d["params"]["mass"] * d["params"]["gravity"])
print(d["piston"]["L"]["value"] / unit, d["piston"]["sigma"]["value"] / unit)
PY
)
{
  echo "# bench/live_coverage.sh at $(git rev-parse --short HEAD), $(date -u +%F): truth from a long run, L* $L, sigma*_Z $S"
  "$build/bench/vibropiston_bench_live_coverage" 16 "$L" "$S"
} | tee bench/results/live_coverage.txt
