#!/usr/bin/env bash
# Statistical error against CPU time for the default scene: standard errors of sigma_Z/L,
# <ell^3>, <ell^4> and T_P/T_L for measurements of 10^2 .. 10^5 collisions per particle
# (4 trajectories each), with the 1/sqrt(time) line through the longest run.
# Usage: bench/error_vs_time.sh [--plot-only] [vibropiston run args...]
# Time is the CPU time of the measurement part: whole-run CPU x duration / (transient + duration).
# Writes bench/results/error_vs_time.csv and, with gnuplot installed, error_vs_time.png.
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${VIBROPISTON:-build/app/vibropiston}
mkdir -p bench/results
plot_only=0
if [ "${1:-}" = "--plot-only" ]; then plot_only=1; shift; fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
durations="100 300 1000 3000 10000 30000 100000"
[ "$plot_only" = 1 ] || for t in $durations; do
  "$bin" run --quiet --out "$tmp/$t" --set duration="$t" --set transient=1000 "$@" > /dev/null
done
[ "$plot_only" = 1 ] || python3 - "$tmp" "$durations" <<'PY'
import json, math, os, sys
tmp, durations = sys.argv[1], sys.argv[2].split()
keys = [("scaled", "sigma_over_L"), ("piston", "ell3"), ("piston", "ell4"), ("gas", "T_P_over_T_L")]
rows = []
for t in durations:
    j = json.load(open(os.path.join(tmp, t, "summary.json")))
    measured = float(t) / (float(t) + j["params"]["transient"])
    rows.append((t, j["perf"]["cpu_seconds"] * measured, [j[g][k]["error"] for g, k in keys]))
last_cpu, last_err = rows[-1][1], rows[-1][2]
with open("bench/results/error_vs_time.csv", "w") as f:
    # ref_*: the 1/sqrt(time) line through the longest run
    f.write("duration,measurement_cpu_seconds," + ",".join(k for _, k in keys) + "," + ",".join("ref_" + k for _, k in keys) + "\n")
    for t, cpu, errs in rows:
        refs = [e * math.sqrt(last_cpu / cpu) for e in last_err]
        f.write(f"{t},{cpu}," + ",".join(map(str, errs)) + "," + ",".join(map(str, refs)) + "\n")
print(open("bench/results/error_vs_time.csv").read(), end="")
PY
if command -v gnuplot > /dev/null; then
  gnuplot <<'GP'
set terminal pngcairo size 900,640 noenhanced
set output 'bench/results/error_vs_time.png'
set datafile separator ','
set logscale xy
set grid
set key top right
set xlabel 'CPU seconds of the measurement (4 trajectories; 10^2 .. 10^5 collisions per particle)'
set ylabel 'standard error'
set title 'vibropiston run, default scene: error against CPU time (dashed: 1/sqrt(time))'
plot for [c=3:6] 'bench/results/error_vs_time.csv' using 2:c with linespoints linecolor c-2 pointtype 7 title columnheader(c), \
     for [c=7:10] '' using 2:c with lines dashtype 2 linecolor c-6 notitle
GP
  echo "wrote bench/results/error_vs_time.png"
else
  echo "gnuplot not installed (apt-get install gnuplot-nox): no PNG"
fi
