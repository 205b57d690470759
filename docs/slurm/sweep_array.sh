#!/bin/bash
# One plan spread over a SLURM job array: task I of N runs `sweep --shard I/N`, every task
# writing into the same sweep directory on a shared filesystem (each point has its own
# directory; plan.json is identical for all shards and written atomically). When all tasks
# are done, `vibropiston analyze DIR` merges them; a task that died is simply resubmitted
# (finished points are skipped, the point in flight is rerun).
#
#   sbatch --array=1-16 docs/slurm/sweep_array.sh assets/plans/fig5_sigma_over_L.toml paper /shared/sweeps/fig5
#
#SBATCH --job-name=vibropiston-sweep
#SBATCH --cpus-per-task=4
#SBATCH --time=24:00:00
#SBATCH --output=vibropiston-%A_%a.log
set -euo pipefail
plan=$1
profile=${2:-paper}
out=${3:-sweeps/$(basename "$plan" .toml)-$profile}
exec vibropiston sweep "$plan" --profile "$profile" --out "$out" \
  --shard "${SLURM_ARRAY_TASK_ID}/${SLURM_ARRAY_TASK_COUNT}" --threads "${SLURM_CPUS_PER_TASK:-1}" --quiet
