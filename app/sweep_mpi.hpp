// `mpirun -np K vibropiston sweep ...`: rank 0 hands out points (longest first) to the other
// ranks as they become free; each rank runs its point's trajectories on its own threads and
// writes the point's results as the threaded sweep does. Built with -DVIBROPISTON_WITH_MPI=ON.
#pragma once

#include "app/cli.hpp"

namespace vp::cli {

// True if this process was started by an MPI launcher (mpirun sets these variables).
bool launched_by_mpi();

// The whole sweep as one MPI job; the exit code of this rank.
int do_sweep_mpi(const SweepArgs& args);

}  // namespace vp::cli
