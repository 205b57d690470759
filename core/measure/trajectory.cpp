#include "core/measure/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <thread>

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

// The most domains one trajectory is cut into: with a disk per cell a box of kRegionsFrom
// disks has at least sqrt(kRegionsFrom) = 316 cells along its longer side, 39 per domain.
constexpr int kMaxDomains = 8;

// Region by region, the collisions at the end of a stretch counted out event by event, so
// the stretch ends at the event it would end at sequentially.
std::uint64_t stepwise_pairs(const SceneParams& s) {
  return std::max<std::uint64_t>(256, static_cast<std::uint64_t>(s.n) / 64);
}

// Region by region, the collisions a window holds at most (a quarter of a collision per
// disk: the threads' start and the window's last events waiting on each other cost little).
std::uint64_t window_pairs(const SceneParams& s) {
  return static_cast<std::uint64_t>(s.n) / 8;
}

}  // namespace

bool runs_by_regions(const SceneParams& scene) {
  return !scene.has_piston() && scene.trajectories == 1 && scene.n >= kRegionsFrom;
}

EngineTuning trajectory_tuning(const SceneParams& scene, int threads) {
  EngineTuning t;
  if (!runs_by_regions(scene)) return t;
  if (threads <= 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  // Strips across the longer side, one per thread (measured fastest on two threads: 2 x 1 at
  // 10^6 disks 1.73x one thread, 4 x 1 1.39x, docs/PERFORMANCE.md). One thread: no domains,
  // the sequential engine under the same schedule (the same trajectory, at its full speed).
  const int domains = std::min(threads, kMaxDomains);
  t.time_schedule = true;
  (scene.width >= scene.height ? t.domains_x : t.domains_z) = domains;
  t.domain_threads = domains;
  return t;
}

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

Trajectory::Trajectory(const SceneParams& scene, std::uint64_t stream, EngineTuning tuning)
    : engine_(std::make_unique<Engine>(scene, stream, tuning)), by_windows_(tuning.time_schedule) {
  const std::uint64_t start = engine_->counters().pair;
  half_ = start + pairs_for(scene, 0.5 * scene.transient);
  pilot_end_ = start + pairs_for(scene, scene.transient);
}

void Trajectory::run_transient(std::uint64_t max_events, std::atomic<std::uint64_t>* pairs_done) {
  Engine& e = *engine_;
  const SceneParams& s = e.scene();
  ProgressCounter progress(e, pairs_done);
  const std::uint64_t start = e.counters().events;
  auto run_until = [&](std::uint64_t pairs) {
    for (std::uint64_t events = 0; e.counters().pair < pairs && events < max_events;
         events = e.counters().events - start) {
      if (!advance(pairs, window_pairs(s), std::numeric_limits<double>::infinity()))
        return true;  // nothing can happen: the phase is over
      if ((e.counters().events & 4095) == 0 || by_windows_) progress.flush();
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
  // By windows, every read ends a window: the time series (of a bulk box: tau and time alone)
  // at most once a bin, not 2000 times a trajectory (windows of 500 collisions at 10^5 disks
  // and 20 per disk ran slower on 2 threads than on one).
  if (by_windows_) cfg_.series_dt = std::max(cfg_.series_dt, bin_time());
  out_ = TrajectoryResult{};
  completed_ = Tally{};
  end_ = e.counters().pair + pairs_for(s, duration);
  t_begin_ = e.now();
  next_sample_ = t_begin_ + 0.5 * cfg_.sample_dt;
  next_series_ = t_begin_;
  next_frame_ = t_begin_;
  next_bin_ = t_begin_ + bin_time();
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
        next_bin_ -= e.last_shift();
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
      // Bins of bin_pairs collisions; by windows, bins of a fixed time holding about as many
      // (or a window's worth), which closes them where no window's end can move them.
      const bool bin_full = by_windows_ ? next_bin_ <= next : e.tally().pair >= cfg_.bin_pairs;
      if (bin_full) {
        e.flush();
        out_.bins.push_back(e.tally());
        completed_ += e.tally();
        e.tally() = Tally{};
        while (by_windows_ && next_bin_ <= next) next_bin_ += bin_time();
      }
      if (!by_windows_) {
        if (!e.step()) break;
        ++events;
        if ((events & 4095) == 0) progress.flush();
        continue;
      }
      // Windows end at the next read (a bin's end among them). Every read is at a time fixed
      // in advance, so neither the windows nor the slices (one may run past its events by a
      // window) nor frames (whose reads end windows too) change a result.
      double stop = std::min({next_sample_, next_series_, next_bin_});
      if (framing && frame_ < cfg_.frames) stop = std::min(stop, next_frame_);
      const std::uint64_t before = e.counters().events;
      if (!advance(end_, window_pairs(s), stop)) break;
      events += e.counters().events - before;
      progress.flush();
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

// A step toward `target_pairs` collisions; by windows, a window of the time the next
// `window_pairs` of them (at most) are expected to take at the rate so far (a function of the
// trajectory alone: the same windows for every number of threads), ending at `stop` at the
// latest, then the last few collisions before the target event by event. False if nothing
// can happen any more.
bool Trajectory::advance(std::uint64_t target_pairs, std::uint64_t window_pairs, double stop) {
  Engine& e = *engine_;
  const std::uint64_t done = e.counters().pair, last = stepwise_pairs(e.scene());
  const double elapsed = e.time_offset() + e.now();
  if (!by_windows_ || done < last || target_pairs <= done + last || !(elapsed > 0)) return e.step();
  const double rate = static_cast<double>(done) / elapsed;  // collisions per unit time
  const double pairs =
      std::min(static_cast<double>(window_pairs), 0.9 * (static_cast<double>(target_pairs - done) - 0.5 * last));
  const std::uint64_t before = e.counters().events;
  e.advance_window(std::min(stop, e.now() + pairs / rate));
  return e.counters().events != before || e.step();  // (a window too short for the next event: one step)
}

// By windows, the time of a bin: of max(bin_pairs, a window's) collisions at the pilots'
// time per collision per disk (sample_dt).
double Trajectory::bin_time() const {
  const SceneParams& s = engine_->scene();
  const double pairs = static_cast<double>(std::max(cfg_.bin_pairs, window_pairs(s)));
  return cfg_.sample_dt * pairs / (0.5 * s.n);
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
  a.io(next_bin_);
  a.io(elapsed_offset_);
  a.io(completed_);
}

void Trajectory::write(ArchiveWriter& a) const {
  auto& self = const_cast<Trajectory&>(*this);
  self.serialize_state(a);
  self.engine_->serialize(a);
}

std::unique_ptr<Trajectory> Trajectory::read(const SceneParams& scene, ArchiveReader& a, EngineTuning tuning) {
  std::unique_ptr<Trajectory> t(new Trajectory());
  t->serialize_state(a);
  if (static_cast<std::int32_t>(t->phase_) < 0 || t->phase_ > Phase::done)
    throw CheckpointError("unknown trajectory phase");
  t->by_windows_ = tuning.time_schedule;
  t->engine_ = Engine::restore(scene, a, tuning);
  if (t->phase_ == Phase::measuring && scene.has_piston())
    t->engine_->attach_dwell(&t->out_.dwell);
  else
    t->engine_->attach_dwell(nullptr);
  return t;
}

}  // namespace vp
