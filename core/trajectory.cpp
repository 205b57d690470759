#include "core/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vp {

namespace {

// Steps until `pairs` disk-disk collisions, reporting progress every few thousand events.
template <class BeforeStep>
void run_pairs(Engine& engine, std::uint64_t pairs_target, std::atomic<std::uint64_t>* pairs_done,
               BeforeStep&& before_step) {
  std::uint64_t reported = engine.counters().pair;
  std::uint64_t since = 0;
  while (engine.counters().pair < pairs_target) {
    before_step();
    if (!engine.step()) break;
    if (++since == 4096) {
      since = 0;
      if (pairs_done) pairs_done->fetch_add(engine.counters().pair - reported, std::memory_order_relaxed);
      reported = engine.counters().pair;
    }
  }
  if (pairs_done) pairs_done->fetch_add(engine.counters().pair - reported, std::memory_order_relaxed);
}

std::uint64_t pairs_for(const SceneParams& s, double tau) {
  return static_cast<std::uint64_t>(std::ceil(tau * s.n / 2));
}

}  // namespace

void Profiles::add(const Profiles& o) {
  samples += o.samples;
  const std::size_t n = std::max(count.size(), o.count.size());
  count.resize(n, 0.0);
  kx.resize(n, 0.0);
  kz.resize(n, 0.0);
  for (std::size_t k = 0; k < o.count.size(); ++k) {
    count[k] += o.count[k];
    kx[k] += o.kx[k];
    kz[k] += o.kz[k];
  }
}

Pilot run_transient(Engine& engine, std::atomic<std::uint64_t>* pairs_done) {
  const SceneParams& s = engine.scene();
  const std::uint64_t start = engine.counters().pair;
  const std::uint64_t half = start + pairs_for(s, 0.5 * s.transient);
  const std::uint64_t end = start + pairs_for(s, s.transient);
  run_pairs(engine, half, pairs_done, [] {});
  // Pilot over the second half (at least a few collisions per particle, even with no transient).
  const std::uint64_t pilot_end = std::max(end, engine.counters().pair + pairs_for(s, 4.0));
  const double z0 = s.has_piston() ? engine.piston_height_at(engine.now()) : 0.0;
  const double t0 = engine.time_offset() + engine.now();
  const double tau0 = engine.tau();
  engine.tally() = Tally{};
  engine.start_measuring(z0, nullptr);
  run_pairs(engine, pilot_end, pairs_done, [] {});
  engine.stop_measuring();
  const Tally t = engine.tally();
  engine.tally() = Tally{};
  Pilot p;
  const double m1 = t.time > 0 ? t.z1 / t.time : 0;
  p.L = z0 + m1;
  p.sigma = t.time > 0 ? std::sqrt(std::max(0.0, t.z2 / t.time - m1 * m1)) : 0;
  const double dtau = engine.tau() - tau0;
  p.time_per_tau = dtau > 0 ? (engine.time_offset() + engine.now() - t0) / dtau : 1.0;
  return p;
}

TrajectoryResult measure(Engine& engine, const MeasureConfig& cfg, std::atomic<std::uint64_t>* pairs_done) {
  const SceneParams& s = engine.scene();
  TrajectoryResult out;
  const std::uint64_t end = engine.counters().pair + pairs_for(s, s.duration);
  const double t_begin = engine.now();
  double next_sample = t_begin + 0.5 * cfg.sample_dt;
  double next_series = t_begin;
  std::uint64_t epoch = engine.epoch();

  auto sample = [&](double t) {
    Tally& tally = engine.tally();
    const double zp = s.has_piston() ? engine.piston_height_at(t) : 0;
    double kinetic = 0;
    for (int i = 0; i < s.n; ++i) {
      double x, z, vx, vz;
      engine.disk_at(i, t, x, z, vx, vz);
      const double kx = s.mass * vx * vx, kz = s.mass * vz * vz;
      kinetic += 0.5 * (kx + kz);
      if (s.has_piston() && zp - z <= s.layer) {
        tally.layer_count += 1;
        tally.layer_kx += kx;
        tally.layer_kz += kz;
      }
      if (!s.has_piston()) z -= s.height * std::floor(z / s.height);
      const auto bin = static_cast<std::size_t>(std::max(0.0, std::floor(z / cfg.profile_bin)));
      if (bin >= out.profiles.count.size()) {
        out.profiles.count.resize(bin + 1, 0.0);
        out.profiles.kx.resize(bin + 1, 0.0);
        out.profiles.kz.resize(bin + 1, 0.0);
      }
      out.profiles.count[bin] += 1;
      out.profiles.kx[bin] += kx;
      out.profiles.kz[bin] += kz;
    }
    tally.samples += 1;
    tally.kinetic_samples += kinetic;
    if (s.has_piston()) out.zv_samples.push_back({zp, engine.piston_velocity_at(t)});
    out.profiles.samples += 1;
  };

  engine.tally() = Tally{};
  out.dwell.width = cfg.dwell_width;
  engine.start_measuring(cfg.z_ref, s.has_piston() ? &out.dwell : nullptr);
  const bool framing = cfg.on_frame && cfg.frames > 0 && cfg.frame_dt > 0;
  std::uint64_t frame = 0;
  double next_frame = t_begin;
  double elapsed_offset = engine.time_offset();  // measured time = now + offset - t_begin
  Tally completed;                                // sum of the finished bins
  auto frames_until = [&](double next, bool measuring) {
    while (framing && frame < cfg.frames && next_frame <= next) {
      const Tally running = [&] {
        Tally r = completed;
        if (measuring) r += engine.tally();
        return r;
      }();
      cfg.on_frame(FrameView{engine, next_frame, frame, measuring, running, out.dwell, cfg.z_ref});
      ++frame;
      next_frame = t_begin + static_cast<double>(frame) * cfg.frame_dt - (engine.time_offset() - elapsed_offset);
    }
  };
  run_pairs(engine, end, pairs_done, [&] {
    if (engine.epoch() != epoch) {
      epoch = engine.epoch();
      next_sample -= engine.last_shift();
      next_series -= engine.last_shift();
      next_frame -= engine.last_shift();
    }
    // Uniform-in-time reads between events: they never change the trajectory.
    const double next = engine.next_event_time();
    frames_until(next, true);
    while (next_sample <= next) {
      sample(next_sample);
      next_sample += cfg.sample_dt;
    }
    while (next_series <= next) {
      const double z = s.has_piston() ? engine.piston_height_at(next_series) : 0;
      const double v = s.has_piston() ? engine.piston_velocity_at(next_series) : 0;
      out.series.push_back({engine.tau(), engine.time_offset() + next_series, z, v});
      next_series += cfg.series_dt;
    }
    if (engine.tally().pair >= cfg.bin_pairs) {
      engine.flush();
      out.bins.push_back(engine.tally());
      if (framing) completed += engine.tally();
      engine.tally() = Tally{};
    }
  });
  engine.stop_measuring();
  if (engine.tally().time > 0) out.bins.push_back(engine.tally());
  if (framing) completed += engine.tally();
  engine.tally() = Tally{};
  out.counters = engine.counters();
  // Frames past the end of the measurement: the statistics above are final.
  while (framing && frame < cfg.frames) {
    const std::uint64_t before = engine.epoch();
    const double next = engine.next_event_time();
    frames_until(next, false);
    if (frame >= cfg.frames || !engine.step()) break;
    if (engine.epoch() != before) next_frame -= engine.last_shift();
  }
  frames_until(std::numeric_limits<double>::infinity(), false);
  return out;
}

}  // namespace vp
