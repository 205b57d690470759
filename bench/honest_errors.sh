#!/usr/bin/env bash
# Honest error bars: K independent seeds of one scene (default 20). For each scalar, the
# spread (standard deviation) of the K values against the mean of their reported standard
# errors; a ratio near 1 (within [0.7, 1.4]) says the reported errors are honest.
# Usage: bench/honest_errors.sh [-k SEEDS] [vibropiston run args...]
# Writes bench/results/honest_errors.csv (one row per scalar).
set -euo pipefail
cd "$(dirname "$0")/.."
seeds=20
if [ "${1:-}" = "-k" ]; then seeds=$2; shift 2; fi
bin=${VIBROPISTON:-build/app/vibropiston}
mkdir -p bench/results
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for k in $(seq 1 "$seeds"); do
  "$bin" run --quiet --out "$tmp/$k" --set seed=$((1000 + k)) "$@" > /dev/null
done
python3 - "$tmp" "$seeds" "$*" <<'PY'
import json, statistics, sys, os
tmp, seeds, args = sys.argv[1], int(sys.argv[2]), sys.argv[3]
runs = [json.load(open(os.path.join(tmp, str(k), "summary.json"))) for k in range(1, seeds + 1)]
fields = [("scaled", "sigma_over_L"), ("piston", "ell3"), ("piston", "ell4"), ("gas", "T_P_over_T_L"),
          ("scaled", "L_star"), ("scaled", "sigma_star"), ("piston", "T_P"), ("gas", "T_L"),
          ("balance", "wall_force_over_weight"), ("balance", "power_in_over_dissipated")]
print(f"{seeds} seeds of: vibropiston run {args}")
print(f"{'scalar':28s} {'mean':>12s} {'spread':>10s} {'mean SE':>10s} {'ratio':>6s}")
with open("bench/results/honest_errors.csv", "w") as f:
    f.write("args,scalar,seeds,mean,spread,mean_error,ratio\n")
    for group, key in fields:
        if not all(group in r and key in r[group] for r in runs):
            continue
        vals = [r[group][key]["value"] for r in runs]
        errs = [r[group][key]["error"] for r in runs]
        spread, mean_err = statistics.stdev(vals), statistics.mean(errs)
        ratio = spread / mean_err if mean_err > 0 else float("nan")
        name = f"{group}.{key}"
        print(f"{name:28s} {statistics.mean(vals):12.6g} {spread:10.3g} {mean_err:10.3g} {ratio:6.2f}")
        f.write(f'"{args}",{name},{seeds},{statistics.mean(vals)},{spread},{mean_err},{ratio}\n')
PY
