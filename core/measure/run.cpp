// A statistics run in three stages: run the trajectories (transients with their pilots, then
// the measurements, in slices between which the run may checkpoint or stop), pool their
// estimates (core/measure/pooling.hpp), and write each output (core/measure/run_output.hpp).
#include "core/measure/run.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <limits>
#include <memory>

#include "core/measure/atomic_file.hpp"
#include "core/measure/checkpoint.hpp"
#include "core/measure/parallel.hpp"
#include "core/measure/pooling.hpp"
#include "core/measure/target_rule.hpp"
#include "core/measure/trajectory.hpp"
#include "core/measure/xyz_dump.hpp"

namespace vp {

namespace fs = std::filesystem;

namespace {

constexpr int kBinsPerTrajectory = 2000;
constexpr int kSeriesPerTrajectory = 2000;

double cpu_seconds() {
  return static_cast<double>(std::clock()) / CLOCKS_PER_SEC;
}

// Wall and CPU time of the run, counting what a resumed run had spent before its checkpoint.
struct RunClock {
  std::chrono::steady_clock::time_point wall_start = std::chrono::steady_clock::now();
  double cpu_start = cpu_seconds();
  double wall_before = 0, cpu_before = 0;  // from the checkpoint

  double wall_seconds() const {
    return wall_before + std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  }
  double cpu_total() const { return cpu_before + cpu_seconds() - cpu_start; }
};

// The common measurement settings for a measurement of `duration` collisions per particle,
// from all trajectories' transient pilots, in trajectory order (deterministic).
MeasureConfig measurement_config(const SceneParams& scene, const std::vector<Pilot>& pilots, double duration) {
  const int n_traj = static_cast<int>(pilots.size());
  double L = 0, sigma_min = std::numeric_limits<double>::infinity(), time_per_tau = 0;
  for (const auto& p : pilots) {
    L += p.L / n_traj;
    sigma_min = std::min(sigma_min, p.sigma);
    time_per_tau += p.time_per_tau / n_traj;
  }
  if (!(sigma_min > 0)) sigma_min = scene.diameter;
  MeasureConfig cfg;
  cfg.z_ref = L;
  cfg.dwell_width = sigma_min / 10;
  cfg.sample_dt = time_per_tau;  // one uniform-in-time sample per collision per particle
  cfg.series_dt = std::max(time_per_tau * duration / kSeriesPerTrajectory, 1e-300);
  // Profiles in bins of d, coarser in tall columns so they stay a few thousand bins long.
  cfg.profile_bin = std::max(scene.diameter, (scene.has_piston() ? L : scene.height) / 1000);
  cfg.bin_pairs =
      std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::ceil(duration * scene.n / 2 / kBinsPerTrajectory)));
  return cfg;
}

// What a stage of a run to a target measured, from its trajectories' results (the pooling
// and the lookup of the targets in its summary, by run_scene).
using StageEvaluation =
    std::function<StageOutcome(const std::vector<TrajectoryResult>&, const MeasureConfig&, double duration)>;

// Runs a scene's trajectories from start (or from a checkpoint) to the end of their
// measurements: one of the scene's duration, or, with a target, the stages of the two-stage
// rule (core/measure/target_rule.hpp). Trajectories advance in slices of events; between
// slices the run reports progress, may write a checkpoint, or stops. Slicing changes nothing
// in a trajectory: it keeps all its state.
class TrajectoryRunner {
 public:
  TrajectoryRunner(const SceneParams& scene, const RunOptions& options, RunClock& clock)
      : scene_(scene),
        options_(options),
        clock_(clock),
        slice_events_(std::max<std::uint64_t>(1, options.slice_events)) {
    const double planned = scene.has_target() ? scene.pilot : scene.duration;
    total_pairs_ = std::ceil((scene.transient + planned + 4.0) * scene.n / 2) * scene.trajectories;
  }

  struct Finished {
    std::vector<TrajectoryResult> results;
    MeasureConfig config;
    TargetProgress targets;      // with a target
    StageOutcome final_outcome;  // with a target: the measurement's
  };

  // With plan_only, a run to a target stops once its pilots have planned the measurement.
  Finished run(const std::vector<Target>& targets, const StageEvaluation& evaluate, bool plan_only = false) {
    plan_only_ = plan_only;
    start_or_resume();
    if (state_.stage == 0)
      run_phase(Trajectory::Phase::pilot_done, [&](Trajectory& t) { t.run_transient(slice_events_, &pairs_done_); });
    Finished out;
    if (targets.empty()) {
      if (state_.stage == 0) start_measurements(scene_.duration);
      measure();
    } else {
      if (state_.stage == 0) {
        state_.targets = start_targets(scene_);
        start_measurements(state_.targets.stage_duration);
      }
      out.final_outcome = run_to_targets(targets, evaluate);
      out.targets = state_.targets;
    }
    out.config = state_.config;
    for (auto& t : state_.trajectories) out.results.push_back(t->take_result());
    state_.trajectories.clear();
    if (dump_) dump_->finish();
    return out;
  }

  // A run that stops without a checkpoint to resume from leaves no partial trajectory file.
  ~TrajectoryRunner() {
    if (dump_ && options_.checkpoint_path.empty()) dump_->discard();
  }

 private:
  void start_or_resume() {
    state_.scene = scene_;
    if (!options_.resume_path.empty()) {
      state_ = read_checkpoint(options_.resume_path, options_.threads);
      require_same_scene(state_.scene, scene_, options_.resume_path);
      pairs_done_ = state_.pairs_done;
      clock_.wall_before = state_.wall_seconds;
      clock_.cpu_before = state_.cpu_seconds;
      const bool measuring = state_.stage == 1 && !state_.trajectories.empty();
      set_up_frames(measuring ? state_.trajectories[0]->frames_done() : 0);
      if (measuring && frame_hook_) state_.trajectories[0]->set_frame_hook(frame_hook_);
      return;
    }
    set_up_frames(0);
    auto& trajectories = state_.trajectories;
    trajectories.resize(scene_.trajectories);
    const EngineTuning tuning = trajectory_tuning(scene_, options_.threads);
    parallel_for(
        scene_.trajectories, options_.threads,
        [&](int k) { trajectories[k] = std::make_unique<Trajectory>(scene_, static_cast<std::uint64_t>(k), tuning); },
        [&] { report_progress(); });
  }

  // Who watches trajectory 0's frames: the renderer (options_.on_frame) or the scene's
  // trajectory file, opened with the frames a checkpoint had written.
  void set_up_frames(std::uint64_t frames_done) {
    frame_hook_ = options_.on_frame;
    frames_ = options_.frames;
    frame_tau_ = options_.frame_tau;
    if (scene_.dump.empty()) return;
    if (options_.on_frame) throw InputError("key 'dump': a run that draws frames cannot write a trajectory file too");
    const fs::path path = fs::path(options_.dump_dir) / scene_.dump;
    dump_ = std::make_unique<XyzDump>(scene_, path.string(), frames_done);
    frame_hook_ = [dump = dump_.get()](const FrameView& v) { dump->write(v); };
    frames_ = dump_frame_count(scene_);
    frame_tau_ = dump_interval_tau(scene_);
  }

  void measure() {
    run_phase(Trajectory::Phase::done, [&](Trajectory& t) { t.run_measurement(slice_events_, &pairs_done_); });
  }

  // The stages of the two-stage rule, each measured then judged, until it is finished; every
  // step between two judgements is one stage started (or the measurement extended) at once,
  // so a checkpoint always holds a stage in flight and a resumed run judges the same way.
  StageOutcome run_to_targets(const std::vector<Target>& targets, const StageEvaluation& evaluate) {
    for (;;) {
      measure();
      std::vector<TrajectoryResult> results;
      for (const auto& t : state_.trajectories) results.push_back(t->result());
      const double measured = state_.targets.stage == TargetStage::extension
                                  ? state_.targets.planned_duration + state_.targets.extension_duration
                                  : state_.targets.stage_duration;
      const StageOutcome outcome = evaluate(results, state_.config, measured);
      advance_targets(scene_, targets, outcome, state_.targets);
      const TargetProgress& next = state_.targets;
      if (next.stage == TargetStage::finished || (plan_only_ && next.stage == TargetStage::measurement)) return outcome;
      total_pairs_ = pairs_done_.load() + std::ceil(next.stage_duration * scene_.n / 2) * scene_.trajectories;
      if (next.stage == TargetStage::extension) {
        for (auto& t : state_.trajectories) t->extend_measurement(next.stage_duration);
      } else if (next.continues_pilot()) {  // a stationary pilot with too few blocks runs on
        for (auto& t : state_.trajectories) t->extend_measurement(next.stage_duration - next.pilots.back().duration);
      } else {
        start_measurements(next.stage_duration);  // a pilot after a drift, or the measurement: fresh sums
      }
    }
  }

  // Every trajectory's measurement of `duration` collisions per particle, with settings from
  // the transients' pilots.
  void start_measurements(double duration) {
    std::vector<Pilot> pilots;
    for (const auto& t : state_.trajectories) pilots.push_back(t->pilot());
    const MeasureConfig cfg = measurement_config(scene_, pilots, duration);
    for (std::size_t k = 0; k < state_.trajectories.size(); ++k) {
      MeasureConfig c = cfg;
      if (k == 0 && frame_hook_) {  // a renderer or the trajectory file watches trajectory 0
        c.on_frame = frame_hook_;
        c.frames = frames_;
        c.frame_dt = frame_tau_ * cfg.sample_dt;  // sample_dt: the time per collision per particle
      }
      state_.trajectories[k]->start_measurement(c, duration);
    }
    state_.stage = 1;
    state_.config = cfg;
  }

  // Slices of `step` on every trajectory not yet in phase `until`, until all are.
  template <class Step>
  void run_phase(Trajectory::Phase until, Step step) {
    auto& trajectories = state_.trajectories;
    for (;;) {
      between_slices();
      const bool all =
          std::all_of(trajectories.begin(), trajectories.end(), [until](const auto& t) { return t->phase() == until; });
      if (all) return;
      parallel_for(
          static_cast<int>(trajectories.size()), options_.threads,
          [&](int k) {
            if (trajectories[k]->phase() != until) step(*trajectories[k]);
          },
          [&] { report_progress(); });
    }
  }

  void between_slices() {
    if (options_.on_slice) options_.on_slice(slice_++);
    const bool stopping = options_.stop && options_.stop->load() != 0;
    const auto now = std::chrono::steady_clock::now();
    const bool due = !options_.checkpoint_path.empty() &&
                     std::chrono::duration<double>(now - last_checkpoint_).count() >= options_.checkpoint_every;
    if ((stopping || due) && !options_.checkpoint_path.empty()) {
      if (dump_) dump_->flush();  // the checkpoint's frame count must be in the file
      state_.pairs_done = pairs_done_.load();
      state_.wall_seconds = clock_.wall_seconds();
      state_.cpu_seconds = clock_.cpu_total();
      write_checkpoint(options_.checkpoint_path, state_);
      last_checkpoint_ = std::chrono::steady_clock::now();
    }
    if (stopping) throw Interrupted(options_.stop->load(), std::min(1.0, pairs_done_.load() / total_pairs_));
  }

  // At most twice a second: fraction done, collisions per second, seconds elapsed.
  void report_progress() {
    if (!options_.progress) return;
    const auto now = std::chrono::steady_clock::now();
    if (now - last_progress_ < std::chrono::milliseconds(500)) return;
    last_progress_ = now;
    const double secs = std::chrono::duration<double>(now - clock_.wall_start).count();
    const double done = static_cast<double>(pairs_done_.load());
    options_.progress(std::min(1.0, done / total_pairs_), secs > 0 ? done / secs : 0, secs);
  }

  const SceneParams& scene_;
  const RunOptions& options_;
  RunClock& clock_;
  double total_pairs_ = 0;            // disk-disk collisions of the run as planned so far, for progress
  const std::uint64_t slice_events_;  // events per trajectory between two looks at the flags
  RunState state_;
  std::atomic<std::uint64_t> pairs_done_{0};
  std::uint64_t slice_ = 0;
  std::unique_ptr<XyzDump> dump_;
  bool plan_only_ = false;
  FrameHook frame_hook_;
  std::uint64_t frames_ = 0;
  double frame_tau_ = 0;
  std::chrono::steady_clock::time_point last_progress_ = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point last_checkpoint_ = std::chrono::steady_clock::now();
};

// A stage's estimates, as run_scene would report them, and each target looked up in them
// (`scene` and `targets` outlive the evaluation).
StageEvaluation stage_evaluation(const SceneParams& scene, const std::vector<Target>& targets) {
  return
      [&scene, &targets](const std::vector<TrajectoryResult>& results, const MeasureConfig& config, double duration) {
        const RunEstimates estimates = pool_estimates(scene, results, config);
        StageOutcome o;
        o.duration = duration;
        o.blocks = estimates.blocking.blocks;
        o.stationary = !estimates.stationarity.tested || estimates.stationarity.stationary();
        o.checks = check_targets(targets, summary_json(scene, estimates, RunTiming{}));
        return o;
      };
}

}  // namespace

RunOutput run_scene(const SceneParams& scene, const RunOptions& options) {
  validate_scene(scene);
  const std::vector<Target> targets = scene_targets(scene);
  if (!targets.empty() && (options.on_frame || options.frames > 0))
    throw InputError("key 'target': a run to a target cannot draw frames (give a duration)");
  RunClock clock;
  const StageEvaluation evaluate = stage_evaluation(scene, targets);
  const TrajectoryRunner::Finished runs = TrajectoryRunner(scene, options, clock).run(targets, evaluate);
  // A run to a target reports the duration it measured.
  SceneParams measured = scene;
  if (!targets.empty()) measured.duration = runs.targets.planned_duration + runs.targets.extension_duration;
  const RunEstimates estimates = pool_estimates(measured, runs.results, runs.config);
  const RunTiming timing{clock.wall_seconds(), clock.cpu_total(), !options.resume_path.empty()};
  RunOutput out;
  out.summary = summary_json(measured, estimates, timing);
  out.table = results_table(measured, estimates, timing);
  if (!targets.empty()) {
    out.summary["target"] = targets_json(targets, runs.targets, runs.final_outcome);
    out.table += targets_table(targets, runs.targets, runs.final_outcome);
  }
  out.timeseries_csv = timeseries_csv(runs.results);
  out.hist_ell_csv = hist_ell_csv(estimates.hist_ell);
  out.profiles_csv = profiles_csv(estimates.profiles);
  out.hist_zv_csv = hist_zv_csv(estimates.joint_zv);
  return out;
}

TargetForecast forecast_targets(const SceneParams& scene, const RunOptions& options) {
  validate_scene(scene);
  const std::vector<Target> targets = scene_targets(scene);
  if (targets.empty()) throw InputError("key 'target': the scene gives no target to forecast");
  RunClock clock;
  const StageEvaluation evaluate = stage_evaluation(scene, targets);
  RunOptions quiet = options;
  quiet.checkpoint_path.clear();
  quiet.resume_path.clear();
  TargetForecast f;
  double pilots = 0;
  try {
    const TrajectoryRunner::Finished runs = TrajectoryRunner(scene, quiet, clock).run(targets, evaluate, true);
    pilots = runs.targets.pilots_duration();
    f.planned_duration = runs.targets.pilot_kept() ? 0 : runs.targets.planned_duration;  // (a kept pilot is all)
    f.binding = targets[runs.targets.binding].key;
  } catch (const InputError& e) {  // a target beyond max_duration: reported, not thrown
    f.problem = e.what();
  }
  f.pilot_cpu_seconds = clock.cpu_total();
  // CPU time scales with the collisions simulated; the pilots measured the cost of one.
  const double simulated = scene.transient + pilots;
  f.predicted_cpu_seconds =
      f.problem.empty() && simulated > 0 ? f.pilot_cpu_seconds * (simulated + f.planned_duration) / simulated : NAN;
  return f;
}

void write_run_output(const RunOutput& output, const std::string& dir) {
  make_output_dir(dir);
  write_file_atomic(dir + "/timeseries.csv", output.timeseries_csv);
  write_file_atomic(dir + "/hist_ell.csv", output.hist_ell_csv);
  write_file_atomic(dir + "/profiles.csv", output.profiles_csv);
  write_file_atomic(dir + "/hist_zv.csv", output.hist_zv_csv);
  write_file_atomic(dir + "/summary.json", output.summary.dump(2) + "\n");  // last: marks the run complete
  std::error_code ec;
  fs::remove(fs::path(dir) / "checkpoint.bin", ec);
}

std::string progress_line(double fraction, double collisions_per_second, double elapsed_seconds) {
  const double left = fraction > 0 ? elapsed_seconds * (1 - fraction) / fraction : 0;
  char line[96];
  std::snprintf(line, sizeof line, "\r  %5.1f%% done, %.3g M collisions/s, %.0f s left   ", 100 * fraction,
                collisions_per_second / 1e6, left);
  return line;
}

}  // namespace vp
