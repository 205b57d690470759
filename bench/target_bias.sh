#!/usr/bin/env bash
# Is the stopping rule of runs to a target unbiased? (issue 26, core/measure/target_rule.hpp)
# On the thermal-wall scene, whose L and sigma_Z are exact (docs/MODEL.md section 5), K seeds
# (default 20) run to a target error on L, K more to one on sigma_Z, and K more to a loose one
# on sigma_Z that the pilot already meets (issue 41: the pilot kept as the measurement). For each
# set: the errors reached against the target (each within +-25% passes; for the loose one, at
# most the target, every pilot kept, and no more simulated than a fixed run of the scene's
# duration), and the mean of the estimates against the exact value (within 3 of its standard
# errors passes). Exit status 1 on a fail.
# Usage: bench/target_bias.sh [-k SEEDS] [-j PARALLEL_RUNS]
# Writes bench/results/target_bias.csv (one row per run) and target_bias.txt (the verdicts).
set -euo pipefail
cd "$(dirname "$0")/.."
seeds=20
jobs=1
while getopts "k:j:" opt; do
  case $opt in
    k) seeds=$OPTARG ;;
    j) jobs=$OPTARG ;;
    *) exit 2 ;;
  esac
done
bin=${VIBROPISTON:-build/app/vibropiston}
mkdir -p bench/results
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# Dilute (packing fraction 0.0016 at the floor): the first-order density shift of L is 0.17%,
# the next order below 1e-5 of L.
scene=(--set wall=thermal --set alpha=1 --set alpha_p=1 --set n=100 --set width=50 --set mass_ratio=10
  --set wall_temperature=1000 --set layer=20 --set transient=200 --set trajectories=4 --set pilot=500)
targets=("piston.L=0.1%" "piston.sigma=0.5%" "piston.sigma=3%")
for t in 0 1 2; do
  for k in $(seq 1 "$seeds"); do
    echo "$bin run --quiet --threads 1 --out $tmp/$t-$k ${scene[*]} --set seed=$((2000 + k)) --target ${targets[$t]}"
  done
done | xargs -P "$jobs" -I{} sh -c '{} > /dev/null'
python3 - "$tmp" "$seeds" "${targets[@]}" <<'PY'
import json, math, os, statistics, sys

tmp, seeds, targets = sys.argv[1], int(sys.argv[2]), sys.argv[3:]

def polygamma(n, x):
    """psi^(n)(x), as core/measure/exact_equilibrium.hpp: recurrence up to x >= 20, then the asymptotic series."""
    bern = [1 / 6, -1 / 30, 1 / 42, -1 / 30, 5 / 66, -691 / 2730, 7 / 6]
    fact = math.factorial(n)
    sign = 1 if n % 2 == 0 else -1
    shift = 0.0
    while x < 20:
        shift -= sign * fact / x ** (n + 1)
        x += 1
    if n == 0:
        s = math.log(x) - 0.5 / x - sum(bern[k - 1] / (2 * k * x ** (2 * k)) for k in range(1, 8))
    else:
        s = math.factorial(n - 1) / x ** n + fact / (2 * x ** (n + 1))
        for k in range(1, 8):
            s += bern[k - 1] * math.factorial(2 * k + n - 1) / math.factorial(2 * k) / x ** (2 * k + n)
        s *= -sign
    return s + shift

# Point particles: exp(-m g Z/T) ~ Beta(M/m, N+1); L shifted by d + N B2/W at first order in density.
n, width, ratio, T, d = 100, 50.0, 10.0, 1000.0, 1.0
a, b = ratio, n + 1.0
exact = {
    "L": T * (polygamma(0, a + b) - polygamma(0, a)) + d + n * math.pi * d * d / 2 / width,
    "sigma": T * math.sqrt(polygamma(1, a) - polygamma(1, a + b)),
}
ok = True
lines = []
with open("bench/results/target_bias.csv", "w") as csv:
    csv.write("target,seed,value,error,wanted,error_over_target,extended,pilots,duration\n")
    for t, target in enumerate(targets):
        key = target.split("=")[0].split(".")[1]
        loose = t == 2
        values, ratios, extended, kept, costs = [], [], 0, 0, []
        for k in range(1, seeds + 1):
            j = json.load(open(os.path.join(tmp, f"{t}-{k}", "summary.json")))
            item = j["target"]["targets"][0]
            values.append(item["value"])
            ratios.append(item["error"] / item["wanted_error"])
            ext = j["target"]["extension_duration"] > 0
            extended += ext
            kept += bool(j["target"].get("pilot_kept", False))
            costs.append(j["counts"]["collisions_per_particle"])
            csv.write(f'{target},{2000 + k},{item["value"]},{item["error"]},{item["wanted_error"]},{ratios[-1]},'
                      f'{int(ext)},{len(j["target"]["pilots"])},{j["target"]["actual_duration"]}\n')
        mean = statistics.mean(values)
        se = statistics.stdev(values) / math.sqrt(len(values))
        dev = (mean - exact[key]) / se
        if loose:  # the scene's fixed run: its transient and the default duration (50000)
            in_band = all(r <= 1 for r in ratios) and kept == seeds and max(costs) <= 200 + 50000
            band = (f"{'all' if in_band else 'NOT all'} met, {kept} pilots kept, at most {max(costs):.0f} collisions "
                    f"per particle simulated (a fixed run: 50200)")
        else:
            in_band = all(0.75 <= r <= 1.25 for r in ratios)
            band = f"{'all' if in_band else 'NOT all'} within +-25%"
        ok = ok and in_band and abs(dev) < 3
        lines.append(f"{target}: {seeds} seeds, errors reached {min(ratios):.3f}-{max(ratios):.3f} of the target "
                     f"(median {statistics.median(ratios):.3f}; {band}), "
                     f"{extended} extended; mean {mean:.6g} +- {se:.2g}, exact {exact[key]:.6g}: {dev:+.2f} SE "
                     f"({'pass' if abs(dev) < 3 else 'FAIL'})")
text = "\n".join(lines) + "\n" + ("target_bias: pass\n" if ok else "target_bias: FAIL\n")
print(text, end="")
open("bench/results/target_bias.txt", "w").write(text)
sys.exit(0 if ok else 1)
PY
