// One trajectory: its transient (with a pilot estimate of L and sigma_Z that sizes the
// histogram and the sampling of the measurement) and its measurement, which fills bins of
// exact time integrals, the dwell histogram of Z, z profiles and a time series.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <vector>

#include "core/engine.hpp"
#include "core/frame.hpp"
#include "core/tally.hpp"

namespace vp {

struct Pilot {
  double L = 0;             // time average of Z over the transient's second half
  double sigma = 0;         // its standard deviation
  double time_per_tau = 0;  // simulated time per collision per particle
};

// Runs the transient (scene.transient collisions per particle) and returns the pilot.
Pilot run_transient(Engine& engine, std::atomic<std::uint64_t>* pairs_done);

struct MeasureConfig {
  double z_ref = 0;          // heights are integrated as Z - z_ref (no cancellation in moments)
  double dwell_width = 1;    // bin width of the dwell histogram of Z
  double sample_dt = 1;      // interval of uniform-in-time samples (layer, profiles, kinetic energy)
  double series_dt = 1;      // interval of the time series
  double profile_bin = 1;    // bin width of the z profiles
  std::uint64_t bin_pairs = 1000;  // disk-disk collisions per measurement bin
  // Frames for a renderer: on_frame at t_begin + k frame_dt for k < frames, read-only. If the
  // measurement ends first, the engine runs on (unmeasured) until the last frame.
  double frame_dt = 0;
  std::uint64_t frames = 0;
  FrameHook on_frame;
};

struct Profiles {
  double samples = 0;
  std::vector<double> count, kx, kz;  // per z bin: sums over samples of disks, m vx^2, m vz^2
  void add(const Profiles& o);
};

struct TrajectoryResult {
  std::vector<Tally> bins;
  DwellHistogram dwell;
  Profiles profiles;
  std::vector<std::array<double, 4>> series;  // tau, t (absolute), Z, V
  std::vector<std::array<double, 2>> zv_samples;  // (Z, V) at the uniform-in-time samples
  Counters counters;                          // whole trajectory, transient included
};

TrajectoryResult measure(Engine& engine, const MeasureConfig& config, std::atomic<std::uint64_t>* pairs_done);

}  // namespace vp
