#!/usr/bin/env bash
# Load balance of an MPI sweep: a plan of 10 points whose costs differ 10x (duration 3000 to
# 30000 collisions per particle), run with `mpirun --oversubscribe -np K` (K - 1 workers, one
# thread each). Reports the job's wall time against the ideal, total CPU time / workers.
# Usage: bench/mpi_balance.sh [K, default 3]   (needs the MPI build)
set -euo pipefail
cd "$(dirname "$0")/.."
ranks=${1:-3}
bin=${VIBROPISTON:-build/app/vibropiston}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_btl_vader_single_copy_mechanism=none
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cat > "$tmp/plan.toml" <<'PLAN'
figure = "5"
title = "load balance: 10 points, costs 1x to 10x"
[base]
n = 100
width = 20
v_wall = 15
trajectories = 1
transient = 10
[grid]
duration = [3000, 6000, 9000, 12000, 15000, 18000, 21000, 24000, 27000, 30000]
[profiles.smoke]
[profiles.quick]
[profiles.paper]
PLAN
start=$(date +%s.%N)
mpirun --oversubscribe -np "$ranks" "$bin" sweep "$tmp/plan.toml" --out "$tmp/out" --threads 1 --quiet > /dev/null
end=$(date +%s.%N)
python3 - "$tmp/out" "$start" "$end" "$ranks" <<'PY'
import glob, json, sys
out, start, end, ranks = sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), int(sys.argv[4])
cpu = [json.load(open(f))["perf"]["wall_seconds"] for f in glob.glob(out + "/points/*/summary.json")]
workers = ranks - 1
wall = end - start
ideal = sum(cpu) / workers
print(f"{len(cpu)} points, point times {min(cpu):.2f} .. {max(cpu):.2f} s ({max(cpu)/min(cpu):.1f}x), total {sum(cpu):.2f} s")
print(f"{workers} workers: wall {wall:.2f} s, ideal (total / workers) {ideal:.2f} s, ratio {wall/ideal:.3f}")
print(f"(a longest-first bound: max(ideal, longest point) = {max(ideal, max(cpu)):.2f} s)")
PY
