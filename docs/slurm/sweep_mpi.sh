#!/bin/bash
# One plan as a single MPI job over many nodes: rank 0 hands out the points (longest first)
# to the other ranks as they become free; each rank runs its point's trajectories on
# --threads cores. Needs the MPI build (cmake -DVIBROPISTON_WITH_MPI=ON). A killed job loses
# only the points in flight: submit it again and finished points are skipped.
#
#   sbatch --nodes=4 --ntasks-per-node=8 --cpus-per-task=4 docs/slurm/sweep_mpi.sh assets/plans/fig9_plateau.toml paper /shared/sweeps/fig9
#
#SBATCH --job-name=vibropiston-mpi
#SBATCH --time=24:00:00
#SBATCH --output=vibropiston-mpi-%j.log
set -euo pipefail
plan=$1
profile=${2:-paper}
out=${3:-sweeps/$(basename "$plan" .toml)-$profile}
# srun starts the ranks under SLURM's PMI; `mpirun` works as well inside the allocation.
srun vibropiston sweep "$plan" --profile "$profile" --out "$out" --threads "${SLURM_CPUS_PER_TASK:-1}"
vibropiston analyze "$out" --quiet
