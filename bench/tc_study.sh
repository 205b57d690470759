#!/usr/bin/env bash
# TC model cost and bias: at alpha = 0.85 (default scene otherwise), runs with
# t_c = 0, 1e-4, 1e-3, 3e-3, 1e-2 mean free times, R seeds each (default 3). For each t_c:
# the scalars pooled over the seeds (inverse-variance mean and error), their shift from
# t_c = 0 in standard errors, the fraction of collisions the model made elastic, and the
# median throughput. The mean free time is measured first, from a t_c = 0 run.
# Usage: bench/tc_study.sh [-r SEEDS] [vibropiston run args...]
# Writes bench/results/tc_study.csv and prints the table.
set -euo pipefail
cd "$(dirname "$0")/.."
reps=3
if [ "${1:-}" = "-r" ]; then reps=$2; shift 2; fi
bin=${VIBROPISTON:-build/app/vibropiston}
mkdir -p bench/results
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
common=(--quiet --set alpha=0.85 --set duration=10000 "$@")
"$bin" run "${common[@]}" --set duration=500 --set trajectories=2 --out "$tmp/pilot" > /dev/null
# mean free time = simulated time per collision per particle, from the time series
t_mf=$(python3 -c "
import csv,sys
rows=[r for r in csv.DictReader(open('$tmp/pilot/timeseries.csv')) if r['trajectory']=='0']
print((float(rows[-1]['t'])-float(rows[0]['t']))/(float(rows[-1]['tau'])-float(rows[0]['tau'])))")
echo "mean free time at alpha = 0.85: $t_mf"
fractions="0 1e-4 1e-3 3e-3 1e-2"
for f in $fractions; do
  tc=$(python3 -c "print($f*$t_mf)")
  for r in $(seq 1 "$reps"); do
    "$bin" run "${common[@]}" --set tc="$tc" --set seed=$((500 + r)) --out "$tmp/$f-$r" > /dev/null
  done
done
python3 - "$tmp" "$reps" "$t_mf" "$fractions" <<'PY'
import json, math, statistics, sys, os
tmp, reps, t_mf, fractions = sys.argv[1], int(sys.argv[2]), float(sys.argv[3]), sys.argv[4].split()
fields = [("scaled", "L_star"), ("scaled", "sigma_over_L"), ("piston", "ell3"), ("piston", "ell4"),
          ("gas", "T_P_over_T_L")]
def pooled(runs, g, k):
    w = [1 / r[g][k]["error"] ** 2 for r in runs]
    v = sum(wi * r[g][k]["value"] for wi, r in zip(w, runs)) / sum(w)
    return v, 1 / math.sqrt(sum(w))
table = {}
for f in fractions:
    runs = [json.load(open(os.path.join(tmp, f"{f}-{r}", "summary.json"))) for r in range(1, reps + 1)]
    rate = statistics.median(r["perf"]["collisions_per_second"] for r in runs)
    elastic = sum(r["counts"]["tc_elastic"] for r in runs) / sum(r["counts"]["pair_collisions"] + r["counts"]["piston_collisions"] for r in runs)
    table[f] = (runs, rate, elastic)
base_runs, base_rate, _ = table["0"]
print(f"t_c in mean free times (t_mf = {t_mf:.6g}); {reps} seeds each; shifts from t_c = 0 in standard errors")
head = f"{'t_c/t_mf':>9s} {'elastic frac':>12s} {'M coll/s':>9s} {'speed ratio':>11s}"
for g, k in fields: head += f" {k:>22s}"
print(head)
with open("bench/results/tc_study.csv", "w") as out:
    out.write("tc_over_mean_free_time,tc,elastic_fraction,collisions_per_second,speed_ratio," +
              ",".join(f"{k},{k}_error,{k}_shift_se" for g, k in fields) + "\n")
    for f in fractions:
        runs, rate, elastic = table[f]
        line = f"{float(f):9.0e} {elastic:12.3g} {rate/1e6:9.3f} {rate/base_rate:11.3f}"
        row = [f, str(float(f) * t_mf), str(elastic), str(rate), str(rate / base_rate)]
        for g, k in fields:
            v, e = pooled(runs, g, k)
            v0, e0 = pooled(base_runs, g, k)
            shift = (v - v0) / math.sqrt(e * e + e0 * e0) if f != "0" else 0.0
            line += f" {v:10.5g}+-{e:7.2g} {shift:+4.1f}"
            row += [str(v), str(e), str(shift)]
        print(line)
        out.write(",".join(row) + "\n")
PY
