#!/usr/bin/env bash
# MPI sweep: `mpirun --oversubscribe -np 3 vibropiston sweep` gives results identical to the
# threaded sweep; killing one rank mid-sweep leaves every finished point intact, and rerunning
# completes the plan with identical results.
# Usage: mpi_sweep_test.sh VIBROPISTON SWEEP_COMPARE
set -euo pipefail
bin=$1
compare=$2
command -v mpirun >/dev/null || { echo "SKIP: mpirun not installed (Debian: openmpi-bin)"; exit 77; }
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1  # CI containers run as root
export OMPI_MCA_btl_vader_single_copy_mechanism=none               # no CMA in containers
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cat > "$tmp/plan.toml" <<'PLAN'
figure = "5"
title = "MPI test plan: costs differ 4x across points"
[base]
n = 30
width = 10
v_wall = 20
[grid]
alpha = [0.9, 0.95]
mass_ratio = [10, 20, 40]
trajectories = [1, 2]
[profiles.smoke]
duration = 10
[profiles.quick]
transient = 200
duration = 6000
[profiles.paper]
duration = 100000
PLAN
"$bin" sweep "$tmp/plan.toml" --out "$tmp/threaded" --threads 2 --quiet > /dev/null
mpirun --oversubscribe -np 3 "$bin" sweep "$tmp/plan.toml" --out "$tmp/mpi" --threads 1 --quiet > "$tmp/mpi.log" 2>&1 ||
  { cat "$tmp/mpi.log"; exit 1; }
"$compare" "$tmp/threaded" "$tmp/mpi" || { echo "FAIL: MPI sweep differs from the threaded one"; exit 1; }

# kill one worker rank mid-sweep
mpirun --oversubscribe -np 3 "$bin" sweep "$tmp/plan.toml" --out "$tmp/killed" --threads 1 --quiet > "$tmp/killed.log" 2>&1 &
job=$!
finished() { ls "$tmp"/killed/points/*/summary.json 2>/dev/null | wc -l; }
for _ in $(seq 1 1000); do [ "$(finished)" -ge 3 ] && break; sleep 0.02; done
victim=$(pgrep -f "vibropiston sweep $tmp/plan.toml --out $tmp/killed" | while read -r p; do
  [ "$(ps -o comm= -p "$p")" = "vibropiston" ] && echo "$p"; done | tail -1)
[ -n "$victim" ] || { echo "FAIL: no rank to kill"; exit 1; }
kill -9 "$victim"
wait "$job" && { echo "FAIL: the job did not notice the killed rank"; exit 1; } || true
done_before=$(finished)
echo "killed rank $victim with $done_before of 12 points finished"
[ "$done_before" -lt 12 ] || { echo "FAIL: the sweep had already finished"; exit 1; }
# every finished point is intact (parses, and equals the threaded result)
for s in "$tmp"/killed/points/*/summary.json; do
  name=$(basename "$(dirname "$s")")
  cmp <(grep -v '"wall_seconds"\|"cpu_seconds"\|"collisions_per_second"\|"events_per_second"' "$s") \
      <(grep -v '"wall_seconds"\|"cpu_seconds"\|"collisions_per_second"\|"events_per_second"' "$tmp/threaded/points/$name/summary.json") \
    || { echo "FAIL: point $name damaged"; exit 1; }
done
mpirun --oversubscribe -np 3 "$bin" sweep "$tmp/plan.toml" --out "$tmp/killed" --threads 1 --quiet > "$tmp/rerun.log" 2>&1 ||
  { cat "$tmp/rerun.log"; exit 1; }
"$compare" "$tmp/threaded" "$tmp/killed" || { echo "FAIL: the resumed MPI sweep differs"; exit 1; }
echo "MPI sweep test passed"
