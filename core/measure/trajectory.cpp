#include "core/measure/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/measure/observables.hpp"

namespace vp {

namespace {

std::uint64_t pairs_for(const SceneParams& s, double tau) {
  return static_cast<std::uint64_t>(std::ceil(tau * s.n / 2));
}

// Reports progress every few thousand events and at the end of a slice.
struct ProgressCounter {
  Engine& engine;
  std::atomic<std::uint64_t>* pairs_done;
  std::uint64_t reported;
  ProgressCounter(Engine& e, std::atomic<std::uint64_t>* p) : engine(e), pairs_done(p), reported(e.counters().pair) {}
  void flush() {
    if (pairs_done) pairs_done->fetch_add(engine.counters().pair - reported, std::memory_order_relaxed);
    reported = engine.counters().pair;
  }
  ~ProgressCounter() { flush(); }
};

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

Trajectory::Trajectory(const SceneParams& scene, std::uint64_t stream)
    : engine_(std::make_unique<Engine>(scene, stream)) {
  const std::uint64_t start = engine_->counters().pair;
  half_ = start + pairs_for(scene, 0.5 * scene.transient);
  pilot_end_ = start + pairs_for(scene, scene.transient);
}

void Trajectory::run_transient(std::uint64_t max_events, std::atomic<std::uint64_t>* pairs_done) {
  Engine& e = *engine_;
  const SceneParams& s = e.scene();
  ProgressCounter progress(e, pairs_done);
  std::uint64_t events = 0;
  auto run_until = [&](std::uint64_t pairs) {
    while (e.counters().pair < pairs && events < max_events) {
      if (!e.step()) return true;  // nothing can happen: the phase is over
      ++events;
      if ((events & 4095) == 0) progress.flush();
    }
    return e.counters().pair >= pairs;
  };
  if (phase_ == Phase::transient) {
    if (!run_until(half_)) return;
    // Pilot over the transient's second half (at least a few collisions per particle).
    pilot_end_ = std::max(pilot_end_, e.counters().pair + pairs_for(s, 4.0));
    pilot_z0_ = s.has_piston() ? e.piston_height_at(e.now()) : 0.0;
    pilot_t0_ = e.time_offset() + e.now();
    pilot_tau0_ = e.tau();
    e.tally() = Tally{};
    e.start_measuring(pilot_z0_, nullptr);
    phase_ = Phase::pilot;
  }
  if (phase_ == Phase::pilot) {
    if (!run_until(pilot_end_)) return;
    e.stop_measuring();
    const Tally t = e.tally();
    e.tally() = Tally{};
    pilot_.L = t.time > 0 ? piston_mean_height(t, pilot_z0_) : pilot_z0_;
    pilot_.sigma = t.time > 0 ? piston_height_sigma(t) : 0;
    const double dtau = e.tau() - pilot_tau0_;
    pilot_.time_per_tau = dtau > 0 ? (e.time_offset() + e.now() - pilot_t0_) / dtau : 1.0;
    phase_ = Phase::pilot_done;
  }
}

void Trajectory::start_measurement(const MeasureConfig& config, double duration) {
  Engine& e = *engine_;
  const SceneParams& s = e.scene();
  cfg_ = config;
  out_ = TrajectoryResult{};
  completed_ = Tally{};
  end_ = e.counters().pair + pairs_for(s, duration);
  t_begin_ = e.now();
  next_sample_ = t_begin_ + 0.5 * cfg_.sample_dt;
  next_series_ = t_begin_;
  next_frame_ = t_begin_;
  elapsed_offset_ = e.time_offset();
  epoch_ = e.epoch();
  frame_ = 0;
  e.tally() = Tally{};
  out_.dwell.width = cfg_.dwell_width;
  e.start_measuring(cfg_.z_ref, s.has_piston() ? &out_.dwell : nullptr);
  phase_ = Phase::measuring;
}

void Trajectory::extend_measurement(double duration) {
  Engine& e = *engine_;
  if (phase_ != Phase::done || (cfg_.on_frame && cfg_.frames > 0))
    throw std::logic_error("extend_measurement: only a finished measurement without frames");
  // The measurement stopped between two events and nothing has happened since: the sums go on
  // where they stopped (its last, short bin stays a bin: bins are exact time integrals).
  end_ = e.counters().pair + pairs_for(e.scene(), duration);
  e.start_measuring(cfg_.z_ref, e.scene().has_piston() ? &out_.dwell : nullptr);
  phase_ = Phase::measuring;
}

void Trajectory::sample(double t) {
  Engine& e = *engine_;
  const SceneParams& s = e.scene();
  Tally& tally = e.tally();
  const double zp = s.has_piston() ? e.piston_height_at(t) : 0;
  double kinetic = 0, momentum = 0, potential = 0;
  for (int i = 0; i < s.n; ++i) {
    double x, z, vx, vz;
    e.disk_at(i, t, x, z, vx, vz);
    const double kx = s.mass * vx * vx, kz = s.mass * vz * vz;
    kinetic += 0.5 * (kx + kz);
    momentum += s.mass * vz;
    potential += s.mass * z;
    if (s.has_piston()) add_layer_sample(tally, zp, z, kx, kz, s.layer);
    if (!s.has_piston()) z -= s.height * std::floor(z / s.height);
    const auto bin = static_cast<std::size_t>(std::max(0.0, std::floor(z / cfg_.profile_bin)));
    if (bin >= out_.profiles.count.size()) {
      out_.profiles.count.resize(bin + 1, 0.0);
      out_.profiles.kx.resize(bin + 1, 0.0);
      out_.profiles.kz.resize(bin + 1, 0.0);
    }
    out_.profiles.count[bin] += 1;
    out_.profiles.kx[bin] += kx;
    out_.profiles.kz[bin] += kz;
  }
  tally.samples += 1;
  tally.kinetic_samples += kinetic;
  if (s.has_piston()) {
    const double v = e.piston_velocity_at(t), big_m = s.piston_mass(), g = s.effective_gravity();
    momentum += big_m * v;
    const double energy = kinetic + 0.5 * big_m * v * v + g * (potential + big_m * zp);
    tally.momentum_samples += momentum;
    tally.momentum2_samples += momentum * momentum;
    tally.energy_samples += energy;
    tally.energy2_samples += energy * energy;
  }
  if (s.has_piston()) out_.zv_samples.push_back({zp, e.piston_velocity_at(t)});
  out_.profiles.samples += 1;
}

void Trajectory::frames_until(double next, bool measuring) {
  Engine& e = *engine_;
  const bool framing = cfg_.on_frame && cfg_.frames > 0 && cfg_.frame_dt > 0;
  while (framing && frame_ < cfg_.frames && next_frame_ <= next) {
    Tally running = completed_;
    if (measuring) running += e.tally();
    cfg_.on_frame(FrameView{e, next_frame_, frame_, measuring, running, out_.dwell, cfg_.z_ref});
    ++frame_;
    next_frame_ = t_begin_ + static_cast<double>(frame_) * cfg_.frame_dt - (e.time_offset() - elapsed_offset_);
  }
}

void Trajectory::run_measurement(std::uint64_t max_events, std::atomic<std::uint64_t>* pairs_done) {
  Engine& e = *engine_;
  const SceneParams& s = e.scene();
  ProgressCounter progress(e, pairs_done);
  std::uint64_t events = 0;
  const bool framing = cfg_.on_frame && cfg_.frames > 0 && cfg_.frame_dt > 0;
  if (phase_ == Phase::measuring) {
    while (e.counters().pair < end_) {
      if (events >= max_events) return;
      if (e.epoch() != epoch_) {
        epoch_ = e.epoch();
        next_sample_ -= e.last_shift();
        next_series_ -= e.last_shift();
        next_frame_ -= e.last_shift();
      }
      // Uniform-in-time reads between events: they never change the trajectory.
      const double next = e.next_event_time();
      frames_until(next, true);
      while (next_sample_ <= next) {
        sample(next_sample_);
        next_sample_ += cfg_.sample_dt;
      }
      while (next_series_ <= next) {
        const double z = s.has_piston() ? e.piston_height_at(next_series_) : 0;
        const double v = s.has_piston() ? e.piston_velocity_at(next_series_) : 0;
        out_.series.push_back({e.tau(), e.time_offset() + next_series_, z, v});
        next_series_ += cfg_.series_dt;
      }
      if (e.tally().pair >= cfg_.bin_pairs) {
        e.flush();
        out_.bins.push_back(e.tally());
        completed_ += e.tally();
        e.tally() = Tally{};
      }
      if (!e.step()) break;
      ++events;
      if ((events & 4095) == 0) progress.flush();
    }
    e.stop_measuring();
    if (e.tally().time > 0) out_.bins.push_back(e.tally());
    completed_ += e.tally();
    e.tally() = Tally{};
    out_.counters = e.counters();
    out_.state_hash = e.state_hash();
    phase_ = Phase::framing;
  }
  if (phase_ == Phase::framing) {
    // Frames past the end of the measurement: the statistics above are final.
    while (framing && frame_ < cfg_.frames) {
      if (events >= max_events) return;
      const std::uint64_t before = e.epoch();
      frames_until(e.next_event_time(), false);
      if (frame_ >= cfg_.frames || !e.step()) break;
      ++events;
      if (e.epoch() != before) next_frame_ -= e.last_shift();
    }
    frames_until(std::numeric_limits<double>::infinity(), false);
    phase_ = Phase::done;
  }
}

TrajectoryResult Trajectory::take_result() {
  TrajectoryResult r = std::move(out_);
  out_ = TrajectoryResult{};
  return r;
}

template <class Archive>
void Trajectory::serialize_state(Archive& a) {
  a.io(phase_);
  a.io(half_);
  a.io(pilot_end_);
  a.io(pilot_z0_);
  a.io(pilot_t0_);
  a.io(pilot_tau0_);
  a.io(pilot_);
  cfg_.serialize(a);
  a.io(out_.bins);
  a.io(out_.dwell.width);
  a.io(out_.dwell.first);
  a.io(out_.dwell.time);
  out_.profiles.serialize(a);
  a.io(out_.series);
  a.io(out_.zv_samples);
  a.io(out_.counters);
  a.io(out_.state_hash);
  a.io(end_);
  a.io(epoch_);
  a.io(frame_);
  a.io(t_begin_);
  a.io(next_sample_);
  a.io(next_series_);
  a.io(next_frame_);
  a.io(elapsed_offset_);
  a.io(completed_);
}

void Trajectory::write(ArchiveWriter& a) const {
  auto& self = const_cast<Trajectory&>(*this);
  self.serialize_state(a);
  self.engine_->serialize(a);
}

std::unique_ptr<Trajectory> Trajectory::read(const SceneParams& scene, ArchiveReader& a) {
  std::unique_ptr<Trajectory> t(new Trajectory());
  t->serialize_state(a);
  if (static_cast<std::int32_t>(t->phase_) < 0 || t->phase_ > Phase::done)
    throw CheckpointError("unknown trajectory phase");
  t->engine_ = Engine::restore(scene, a);
  if (t->phase_ == Phase::measuring && scene.has_piston())
    t->engine_->attach_dwell(&t->out_.dwell);
  else
    t->engine_->attach_dwell(nullptr);
  return t;
}

}  // namespace vp
