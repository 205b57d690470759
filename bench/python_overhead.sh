#!/usr/bin/env bash
# The Python module's overhead: collisions/s of vibropiston.run against `vibropiston run` on the
# default scene (shortened), alternating the two, medians of K runs each (perf.collisions_per_second
# of each run's own summary). Appends to bench/results/python_overhead.csv.
#   bench/python_overhead.sh [BUILD_DIR] [K] [DURATION]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
runs=${2:-5}
duration=${3:-10000}
python=${PYTHON:-/usr/bin/python3}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for k in $(seq "$runs"); do
  "$build/app/vibropiston" run --quiet --threads 2 --set duration="$duration" --out "$tmp/cli_$k" >/dev/null
  PYTHONPATH="$build/python" "$python" - "$duration" "$tmp/py_$k.json" <<'PY'
import json, sys
import vibropiston as vp
result = vp.run(vp.scene(duration=float(sys.argv[1])), threads=2, progress=False)
json.dump(result.summary, open(sys.argv[2], "w"))
PY
done
"$python" - "$tmp" "$runs" "$duration" <<'PY'
import json, statistics, sys, os, datetime, platform
tmp, runs, duration = sys.argv[1], int(sys.argv[2]), sys.argv[3]
cli = [json.load(open(os.path.join(tmp, "cli_%d" % k, "summary.json")))["perf"]["collisions_per_second"] for k in range(1, runs + 1)]
py = [json.load(open(os.path.join(tmp, "py_%d.json" % k)))["perf"]["collisions_per_second"] for k in range(1, runs + 1)]
ratio = statistics.median(py) / statistics.median(cli)
print("vibropiston run: median %.4g M collisions/s (%s)" % (statistics.median(cli) / 1e6, " ".join("%.3g" % (c / 1e6) for c in cli)))
print("vibropiston.run: median %.4g M collisions/s (%s)" % (statistics.median(py) / 1e6, " ".join("%.3g" % (c / 1e6) for c in py)))
print("ratio python/cli: %.4f" % ratio)
path = "bench/results/python_overhead.csv"
new = not os.path.exists(path)
with open(path, "a") as f:
    if new:
        f.write("date,host,duration,runs,cli_median,python_median,ratio\n")
    f.write("%s,%s,%s,%d,%.6g,%.6g,%.4f\n" % (datetime.date.today(), platform.node(), duration, runs,
                                            statistics.median(cli), statistics.median(py), ratio))
PY
