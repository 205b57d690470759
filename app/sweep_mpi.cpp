#include "app/sweep_mpi.hpp"

#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <numeric>
#include <thread>

#include "core/engine/engine.hpp"
#include "core/measure/atomic_file.hpp"
#include "core/research/plan.hpp"
#include "core/research/sweep.hpp"

namespace vp::cli {

namespace {

constexpr int kTagRequest = 1;  // worker -> 0: ready (payload: the point it finished, or -1)
constexpr int kTagAssign = 2;   // 0 -> worker: run this point (payload: index, or -1 to stop)
constexpr int kTagFailed = 3;   // worker -> 0: the point failed (payload: index); its message went to stderr

}  // namespace

bool launched_by_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK", "MPI_LOCALNRANKS"})
    if (std::getenv(v)) return true;
  return false;
}

int do_sweep_mpi(const SweepArgs& args) {
  MPI_Init(nullptr, nullptr);
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  auto finish = [&](int code) {
    MPI_Finalize();
    return code;
  };
  // Every rank reads the plan (same file, same points, same order); only rank 0 writes plan.json.
  Plan plan;
  SweepOptions options;
  std::vector<PlanPoint> points;
  try {
    if (size < 2) throw InputError("an MPI sweep needs at least 2 ranks (rank 0 hands out the points)");
    if (!args.shard.empty()) throw InputError("--shard and an MPI job do not combine: use one or the other");
    plan = load_plan_argument(args.plan_file);
    options.profile = sweep_profile(plan, args.profile, args.profile_given);
    options.threads = args.threads;
    options.checkpoint_every = args.checkpoint_every;
    options.out_dir = args.out_dir.empty() ? "sweeps/" + plan.name + "-" + options.profile : args.out_dir;
    points = expand_plan(plan, options.profile);
  } catch (const std::runtime_error& e) {
    if (rank == 0) std::fprintf(stderr, "vibropiston: error: %s\n", e.what());
    return finish(2);
  }

  if (rank == 0) {
    SweepState state;
    int code = 0;
    try {
      state = prepare_sweep(plan, options);
    } catch (const std::runtime_error& e) {
      std::fprintf(stderr, "vibropiston: error: %s\n", e.what());
      code = 2;
    }
    // the work list: unfinished points, longest first (ties in plan order)
    std::vector<int> todo;
    double total = 0;
    for (std::size_t k = 0; k < state.points.size(); ++k)
      if (!state.finished[k]) {
        todo.push_back(static_cast<int>(k));
        total += state.points[k].cost();
      }
    std::stable_sort(todo.begin(), todo.end(),
                     [&](int a, int b) { return state.points[a].cost() > state.points[b].cost(); });
    const int skipped = static_cast<int>(state.points.size() - todo.size());
    if (!args.quiet && code == 0)
      std::fprintf(stderr, "MPI sweep of plan %s (%s): %zu points, %d already done, %d worker ranks\n",
                   plan.name.c_str(), options.profile.c_str(), state.points.size(), skipped, size - 1);
    const auto start = std::chrono::steady_clock::now();
    std::size_t next = 0;
    int running = 0, done = 0, failed = 0, stopped = 0;
    double done_cost = 0;
    // Serve requests until every worker has been told to stop.
    while (stopped < size - 1) {
      int payload = -1;
      MPI_Status status;
      // Wait without spinning: a blocking receive busy-polls in OpenMPI and would take a core
      // from the workers on the coordinator's node.
      MPI_Request request;
      MPI_Irecv(&payload, 1, MPI_INT, MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &request);
      for (int arrived = 0;;) {
        MPI_Test(&request, &arrived, &status);
        if (arrived) break;
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
      }
      if (status.MPI_TAG == kTagFailed) {
        ++failed;
        --running;
        code = 3;
        continue;  // the worker stops after reporting; count it below when it asks again
      }
      if (payload >= 0) {
        --running;
        ++done;
        done_cost += state.points[payload].cost();
        if (!args.quiet) {  // one line per point: batch logs have no carriage returns
          const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
          std::fprintf(stderr, "  %d/%zu points done (%.0f%% of the work) after %.0f s: %s\n", done, todo.size(),
                       total > 0 ? 100 * done_cost / total : 100.0, secs, state.points[payload].name.c_str());
        }
      }
      int assign = -1;
      if (code == 0 && next < todo.size()) {
        assign = todo[next++];
        ++running;
      } else {
        ++stopped;
      }
      MPI_Send(&assign, 1, MPI_INT, status.MPI_SOURCE, kTagAssign, MPI_COMM_WORLD);
    }
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (code == 0)
      std::cout << "sweep " << plan.name << " (" << options.profile << ", MPI, " << size - 1
                << " workers): " << state.points.size() << " points, " << done << " run, " << skipped
                << " already done, in " << secs << " s; results in " << options.out_dir << "\n";
    (void)failed;
    return finish(code);
  }

  // Workers: ask for a point, run it, report, until told to stop.
  int finished_point = -1;
  int code = 0;
  for (;;) {
    MPI_Send(&finished_point, 1, MPI_INT, 0, kTagRequest, MPI_COMM_WORLD);
    int index = -1;
    MPI_Recv(&index, 1, MPI_INT, 0, kTagAssign, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (index < 0) break;
    try {
      run_point(points.at(static_cast<std::size_t>(index)), options);
      finished_point = index;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "vibropiston: rank %d, point %s: %s\n", rank, points[index].name.c_str(), e.what());
      MPI_Send(&index, 1, MPI_INT, 0, kTagFailed, MPI_COMM_WORLD);
      finished_point = -1;
      code = 3;
    }
  }
  return finish(code);
}

}  // namespace vp::cli
