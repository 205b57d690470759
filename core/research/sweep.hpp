// Running a plan: every point of the grid (or a shard of them) into its own directory,
// resumable point by point.
#pragma once

#include <atomic>
#include <functional>
#include <string>

#include "core/research/plan.hpp"

namespace vp {

struct SweepOptions {
  std::string profile = "quick";
  std::string out_dir;
  int threads = 0;      // per point (its trajectories); 0: all cores
  int shard_index = 1;  // this process runs the points k with k % shard_count == shard_index - 1
  int shard_count = 1;
  // (fraction of this shard's work done, disk-disk collisions per second, seconds left,
  //  current point's name, points done, points in this shard)
  std::function<void(double, double, double, const std::string&, int, int)> progress;
  double checkpoint_every = 300;           // a point in flight checkpoints into its directory
  const std::atomic<int>* stop = nullptr;  // see RunOptions::stop
};

struct SweepResult {
  int points = 0;   // in this shard
  int skipped = 0;  // already finished in out_dir
  int ran = 0;
};

// Points of this shard, in run order.
std::vector<PlanPoint> shard_points(const std::vector<PlanPoint>& all, int shard_index, int shard_count);

// Directory of a point's results inside a sweep directory.
std::string point_dir(const std::string& out_dir, const PlanPoint& point);

// True if dir holds the finished results of exactly this point's scene; throws OutputError
// if it holds a summary of another scene (a sweep directory reused for another plan).
bool point_finished(const std::string& dir, const PlanPoint& point);

struct SweepState {
  std::vector<PlanPoint> points;  // this shard's, in run order
  std::vector<bool> finished;     // already done in out_dir
};

// Writes out_dir/plan.json (refusing a directory that holds another plan or profile) and
// finds which of the shard's points are already finished.
SweepState prepare_sweep(const Plan& plan, const SweepOptions& options);

// Runs one point and writes its results into its directory (summary.json last).
void run_point(const PlanPoint& point, const SweepOptions& options, const std::function<void(double)>& progress = {});

// prepare_sweep, then every unfinished point of the shard in order. A killed sweep loses at
// most the point in flight.
SweepResult run_sweep(const Plan& plan, const SweepOptions& options);

}  // namespace vp
