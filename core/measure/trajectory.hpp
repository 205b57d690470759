// One trajectory: its transient (with a pilot estimate of L and sigma_Z that sizes the
// histogram and the sampling of the measurement) and its measurement, which fills bins of
// exact time integrals, the dwell histogram of Z, z profiles and a time series. It runs in
// slices of events and keeps all of its state in the object, so a run can stop between
// slices, be checkpointed, and continue bit-identically.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <vector>

#include "core/engine/engine.hpp"
#include "core/engine/tally.hpp"
#include "core/measure/frame.hpp"

namespace vp {

struct Pilot {
  double L = 0;             // time average of Z over the transient's second half
  double sigma = 0;         // its standard deviation
  double time_per_tau = 0;  // simulated time per collision per particle
};

struct MeasureConfig {
  double z_ref = 0;                // heights are integrated as Z - z_ref (no cancellation in moments)
  double dwell_width = 1;          // bin width of the dwell histogram of Z
  double sample_dt = 1;            // interval of uniform-in-time samples (layer, profiles, kinetic energy)
  double series_dt = 1;            // interval of the time series
  double profile_bin = 1;          // bin width of the z profiles
  std::uint64_t bin_pairs = 1000;  // disk-disk collisions per measurement bin
  // Frames for a renderer: on_frame at t_begin + k frame_dt for k < frames, read-only. If the
  // measurement ends first, the engine runs on (unmeasured) until the last frame.
  double frame_dt = 0;
  std::uint64_t frames = 0;
  FrameHook on_frame;
  template <class Archive>
  void serialize(Archive& a) {  // everything but the hook
    a.io(z_ref);
    a.io(dwell_width);
    a.io(sample_dt);
    a.io(series_dt);
    a.io(profile_bin);
    a.io(bin_pairs);
    a.io(frame_dt);
    a.io(frames);
  }
};

struct Profiles {
  double samples = 0;
  std::vector<double> count, kx, kz;  // per z bin: sums over samples of disks, m vx^2, m vz^2
  void add(const Profiles& o);
  template <class Archive>
  void serialize(Archive& a) {
    a.io(samples);
    a.io(count);
    a.io(kx);
    a.io(kz);
  }
};

struct TrajectoryResult {
  std::vector<Tally> bins;
  DwellHistogram dwell;
  Profiles profiles;
  std::vector<std::array<double, 4>> series;      // tau, t (absolute), Z, V
  std::vector<std::array<double, 2>> zv_samples;  // (Z, V) at the uniform-in-time samples
  Counters counters;                              // whole trajectory, transient included
  std::uint64_t state_hash = 0;                   // Engine::state_hash at the end of the measurement
};

// Region by region (core/engine/domains.hpp, docs/MODEL.md section 6): a run of one trajectory
// of a bulk box of at least kRegionsFrom disks runs it under the time schedule, in windows of
// time, and on K threads in K domains: every number of threads gives the same trajectory (the
// sequential engine's under the time schedule) and the same statistics, bit for bit.
constexpr int kRegionsFrom = 100000;
bool runs_by_regions(const SceneParams& scene);
EngineTuning trajectory_tuning(const SceneParams& scene, int threads);  // threads 0: all cores

class Trajectory {
 public:
  enum class Phase : std::int32_t { transient, pilot, pilot_done, measuring, framing, done };

  Trajectory(const SceneParams& scene, std::uint64_t stream, EngineTuning tuning = {});
  Phase phase() const { return phase_; }
  Engine& engine() { return *engine_; }

  // Runs the transient for at most `max_events` events; phase() is pilot_done at its end.
  void run_transient(std::uint64_t max_events, std::atomic<std::uint64_t>* pairs_done);
  const Pilot& pilot() const { return pilot_; }
  // Starts a measurement of `duration` collisions per particle from fresh sums (a run to a
  // target measures several times: its pilots, then the measurement).
  void start_measurement(const MeasureConfig& config, double duration);
  // Continues a finished measurement (phase done, no frames) by `duration` collisions per
  // particle into the same sums, bins and series, as if it had been planned that long.
  void extend_measurement(double duration);
  // Runs the measurement (and frames past its end) for at most `max_events` events; phase()
  // is done at its end.
  void run_measurement(std::uint64_t max_events, std::atomic<std::uint64_t>* pairs_done);
  const TrajectoryResult& result() const { return out_; }
  TrajectoryResult take_result();

  void set_frame_hook(FrameHook hook) { cfg_.on_frame = std::move(hook); }
  std::uint64_t frames_done() const { return frame_; }
  void write(ArchiveWriter& a) const;
  // Reads a trajectory of `scene` back, to run with `tuning` (throws CheckpointError).
  static std::unique_ptr<Trajectory> read(const SceneParams& scene, ArchiveReader& a, EngineTuning tuning = {});

 private:
  Trajectory() = default;
  template <class Archive>
  void serialize_state(Archive& a);
  void sample(double t);
  void frames_until(double next, bool measuring);
  bool advance(std::uint64_t target_pairs, std::uint64_t window_pairs, double stop);
  double bin_time() const;

  std::unique_ptr<Engine> engine_;
  bool by_windows_ = false;  // runs_by_regions: windows of time (advance), else event by event
  Phase phase_ = Phase::transient;
  // transient
  std::uint64_t half_ = 0, pilot_end_ = 0;
  double pilot_z0_ = 0, pilot_t0_ = 0, pilot_tau0_ = 0;
  Pilot pilot_;
  // measurement
  MeasureConfig cfg_;
  TrajectoryResult out_;
  std::uint64_t end_ = 0, epoch_ = 0, frame_ = 0;
  double t_begin_ = 0, next_sample_ = 0, next_series_ = 0, next_frame_ = 0, elapsed_offset_ = 0;
  double next_bin_ = 0;  // by windows: the time the current bin closes
  Tally completed_;      // sum of the finished bins (for frames)
};

}  // namespace vp
