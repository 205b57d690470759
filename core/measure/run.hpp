// A full statistics run of one scene: independent trajectories in parallel, pooled into
// estimates with honest errors, and the output files' contents (formats in docs/OUTPUT.md).
#pragma once

#include <atomic>
#include <functional>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "core/engine/scene.hpp"
#include "core/measure/frame.hpp"
#include "core/measure/parallel.hpp"
#include "core/measure/run_output.hpp"

namespace vp {

struct RunOptions {
  int threads = 0;  // 0: all cores
  // Called about twice a second from the calling thread with (fraction done, disk-disk
  // collisions per second, seconds elapsed).
  std::function<void(double, double, double)> progress;
  // Frames of trajectory 0 for a renderer: `frames` calls, `frame_tau` collisions per particle
  // of simulated time apart (converted with the pilots' mean time per collision per
  // particle), from the start of its measurement. Read-only: statistics are unchanged.
  FrameHook on_frame;
  double frame_tau = 0;
  std::uint64_t frames = 0;
  // Directory that a relative `dump` path of the scene is taken in ("": the working directory).
  std::string dump_dir;
  // Checkpoints: the whole state written to checkpoint_path every checkpoint_every seconds
  // (between slices of events; "" for none), and resume_path to continue from one.
  std::string checkpoint_path;
  double checkpoint_every = 300;
  std::string resume_path;
  // Set (by a signal handler) to stop: a checkpoint is written, then Interrupted is thrown.
  const std::atomic<int>* stop = nullptr;
  // Events each trajectory runs between two looks at the stop flag and the checkpoint timer,
  // and a call after each such slice with its number (tests).
  std::uint64_t slice_events = 1u << 18;
  std::function<void(std::uint64_t)> on_slice;
};

// The run stopped on request (a signal) after writing its checkpoint.
struct Interrupted : std::runtime_error {
  Interrupted(int signal_number, double fraction_done)
      : std::runtime_error("interrupted"), signal(signal_number), fraction(fraction_done) {}
  int signal;
  double fraction;
};

struct RunOutput {
  nlohmann::json summary;  // summary.json
  std::string table;       // readable table for stdout
  std::string timeseries_csv;
  std::string hist_ell_csv;
  std::string profiles_csv;
  std::string hist_zv_csv;  // joint distribution of (ell, V/sigma_V) and the product of its marginals
};

RunOutput run_scene(const SceneParams& scene, const RunOptions& options);

// What the pilots of a run to a target predict (sweep --dry-run): the measurement's planned
// length and the whole run's CPU time (pilots, transient and measurement; an extension, rare,
// not counted), or the problem (a target beyond max_duration) in one line.
struct TargetForecast {
  double pilot_cpu_seconds = 0;  // spent on the transient and the pilots, to forecast
  double planned_duration = 0;   // collisions per particle
  double predicted_cpu_seconds = 0;
  std::string binding;  // the target that sets the duration
  std::string problem;  // "" or why the run would stop after its pilots
};
TargetForecast forecast_targets(const SceneParams& scene, const RunOptions& options);

// Writes summary.json, timeseries.csv, hist_ell.csv, hist_zv.csv, profiles.csv into dir
// (each atomically, summary.json last), then removes the finished run's dir/checkpoint.bin.
void write_run_output(const RunOutput& output, const std::string& dir);

// The progress line of a run on a terminal ("\r  42.0% done, 1.2 M collisions/s, 30 s left").
std::string progress_line(double fraction, double collisions_per_second, double elapsed_seconds);

}  // namespace vp
