#include "core/measure/live.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/engine/format.hpp"
#include "core/measure/live_controls.hpp"
#include "core/measure/observables.hpp"
#include "core/measure/pooling.hpp"
#include "core/measure/statistics.hpp"

namespace vp {

namespace {
constexpr double kMinSegmentTau = 20;  // shorter segments are too noisy to keep

// A scene the live simulation can show: valid, and with a piston.
void check_live_scene(const SceneParams& scene) {
  validate_scene(scene);
  if (!scene.has_piston()) throw InputError("key 'wall' = periodic: the viewer shows a piston scene");
}
}  // namespace

LiveSimulation::LiveSimulation(const SceneParams& scene) : scene_(scene) {
  rebuild(scene_, false);
}

void LiveSimulation::rebuild(const SceneParams& scene, bool keep_state) {
  check_live_scene(scene);
  if (keep_state && engine_) {
    Engine& old = *engine_;
    const double t = old.now();
    std::vector<DiskState> disks(old.disks());
    for (int i = 0; i < old.disks(); ++i) {
      DiskState& d = disks[i];
      old.disk_at(i, t, d.x, d.z, d.vx, d.vz);
      d.t = 0;
    }
    PistonState p{old.piston_height_at(t), old.piston_velocity_at(t), 0};
    tau_base_ += old.tau();
    // a new stream for each rebuild: the thermal wall's draws stay independent
    engine_ = std::make_unique<Engine>(scene, disks, p, 1000 + ++rebuilds_);
  } else {
    tau_base_ = 0;
    engine_ = std::make_unique<Engine>(scene, 0);
    ++rebuilds_;
    engine_->advance_collisions_per_particle(2);  // a first time-per-collision estimate
  }
  scene_ = scene;
  frame_abs_ = engine_->time_offset() + engine_->now();
  if (!(time_per_tau_ > 0) || !keep_state) {
    const double tau = engine_->tau();
    time_per_tau_ = tau > 0 ? frame_abs_ / tau : 1.0;
  }
  begin_settling();
}

void LiveSimulation::begin_settling() {
  engine_->stop_measuring();
  engine_->tally() = Tally{};
  dwell_ = DwellHistogram{};
  measured_time_ = 0;
  settle_until_tau_ = tau() + scene_.transient;
  settle_start_abs_ = engine_->time_offset() + engine_->now();
  settle_start_tau_ = tau();
  if (!settling()) restart_statistics();
}

// One frame of the transient: up to kSettleEventsPerFrame events, the frame at the last one.
void LiveSimulation::settle_step() {
  Engine& e = *engine_;
  const double before_abs = frame_abs_, before_tau = e.tau();
  const double target = settle_until_tau_ - tau_base_;  // in the engine's own count
  for (std::uint64_t k = 0; k < kSettleEventsPerFrame && e.tau() < target; ++k)
    if (!e.step()) break;
  frame_abs_ = std::max(frame_abs_, e.time_offset() + e.now());
  ++frame_;
  const double dtau = e.tau() - before_tau;
  if (dtau > 0) time_per_tau_ = 0.9 * time_per_tau_ + 0.1 * (frame_abs_ - before_abs) / dtau;
  if (!settling()) restart_statistics();
}

void LiveSimulation::restart_statistics() {
  // The pace's conversion from the whole transient, then fixed while measuring: frames at equal
  // steps of time sample the steady state fairly, while steps following the collision rate
  // came more often when the gas was compressed (the time-averaged profile read 0.2% too many
  // disks in its second band, 4 SE over 8 seeds).
  const double settled_tau = tau() - settle_start_tau_;
  if (settled_tau >= kMinSegmentTau)
    time_per_tau_ = (engine_->time_offset() + engine_->now() - settle_start_abs_) / settled_tau;
  engine_->stop_measuring();
  engine_->tally() = Tally{};
  z_ref_ = engine_->piston_height_at(engine_->now());
  dwell_ = DwellHistogram{};
  dwell_.width = std::max(engine_->scene().diameter, 1e-3 * z_ref_);
  engine_->start_measuring(z_ref_, &dwell_);
  restart_tau_ = tau();
  measured_time_ = 0;
  blocks_.clear();
  block_start_ = Tally{};
  block_start_tau_ = restart_tau_;
  slowest_tau_bins_ = 0.5;
  error_shown_ = false;
  profile_.restart(z_ref_);
}

void LiveSimulation::close_block() {
  Tally block = engine_->tally();
  block -= block_start_;
  blocks_.push_back(block);
  block_start_ = engine_->tally();
  block_start_tau_ = tau();
  // The largest estimate so far: a short series' estimate fluctuates low as often as high, and
  // blocks sized from a low one would show an error too small just when it first appears.
  if (blocks_.size() >= kMinBins)
    slowest_tau_bins_ = std::max(slowest_tau_bins_, slowest_correlation_time(scene_, {blocks_}));
  // Once shown, an error stays (a longer correlation time found later may leave fewer than
  // kMinBlocks blocks for a while: the error then rests on fewer, rather than flickering off).
  const std::size_t blocks = blocks_.size() / static_cast<std::size_t>(block_length_bins(slowest_tau_bins_));
  error_shown_ = error_shown_ || blocks >= static_cast<std::size_t>(kMinBlocks);
}

LiveEstimate LiveSimulation::blocked(const Estimator& f) const {
  if (settling()) return {};
  LiveEstimate r{f(engine_->tally()), std::nan("")};
  // The run's rule (core/measure/pooling.hpp): blocks of 10 integrated correlation times of
  // the slowest series, and no error until kMinBlocks of them exist. A fixed block of 25
  // collisions per particle, even merged while 6 remained, covered the truth within one error
  // in 1 to 9 of 16 equilibrium seeds (bench/live_coverage.cpp).
  const std::vector<Tally> blocks = make_blocks({blocks_}, block_length_bins(slowest_tau_bins_));
  if (blocks.size() >= (error_shown_ ? 2 : static_cast<std::size_t>(kMinBlocks)))
    r.error = estimate(blocks, {}, f).error;  // (statistics.hpp: the run's own jackknife)
  return r;
}

LiveEstimate LiveSimulation::temperature_ratio() const {
  const double piston_mass = scene_.piston_mass();
  return blocked([piston_mass](const Tally& x) {
    return x.time > 0 && x.layer_count > 0 ? piston_temperature(x, piston_mass) / layer_temperature(x) : std::nan("");
  });
}

LiveEstimate LiveSimulation::mean_height() const {
  const double z_ref = z_ref_;
  return blocked([z_ref](const Tally& x) { return x.time > 0 ? piston_mean_height(x, z_ref) : std::nan(""); });
}

LiveEstimate LiveSimulation::height_sigma() const {
  return blocked([](const Tally& x) { return x.time > 0 ? piston_height_sigma(x) : std::nan(""); });
}

LiveEstimate LiveSimulation::force_balance() const {
  const Tally& t = engine_->tally();
  if (settling() || !(t.time > 0)) return {};
  const double weight = total_weight(scene_);
  // (the error from the momentum's variance over the frames: none before kMinBalanceSamples of
  // them, since a few frames, as at a fast pace, understate it)
  const double error = t.samples >= kMinBalanceSamples
                           ? balance_error(t.samples, t.momentum_samples, t.momentum2_samples, weight * t.time, 1)
                           : std::nan("");
  return {time_mean(t.wall_momentum, t) / weight, error};
}

LiveSegment LiveSimulation::current() const {
  LiveSegment s;
  s.scene = scene_as_text(scene_);
  s.scene.erase("mass_ratio");
  s.mass_ratio = scene_.mass_ratio;
  if (settling()) {  // nothing measured yet
    s.L = s.sigma = s.T_P = s.T_L = std::nan("");
    return s;
  }
  s.tau = tau() - restart_tau_;
  const PistonReadouts r = piston_readouts(engine_->tally(), z_ref_, scene_.piston_mass());
  s.L = r.L;
  s.sigma = r.sigma;
  s.T_P = r.T_P;
  s.T_L = r.T_L;
  s.L_error = mean_height().error;
  s.sigma_error = height_sigma().error;
  const double piston_mass = scene_.piston_mass();
  s.T_P_error = blocked([piston_mass](const Tally& x) {
                  return x.time > 0 ? piston_temperature(x, piston_mass) : std::nan("");
                }).error;
  return s;
}

void LiveSimulation::advance(double tau) {
  if (settling()) {
    settle_step();
    return;
  }
  Engine& e = *engine_;
  const double before_abs = frame_abs_;
  frame_abs_ += tau * time_per_tau_;
  e.advance_to(frame_abs_ - e.time_offset());
  e.flush();
  // the layer's temperature, sampled at the frame time (uniform in time at a steady speed)
  Tally& t = e.tally();
  const double local = frame_abs_ - e.time_offset();
  const double zp = e.piston_height_at(local);
  double momentum = scene_.piston_mass() * e.piston_velocity_at(local);  // for the force balance's error
  for (int i = 0; i < e.disks(); ++i) {
    double x, z, vx, vz;
    e.disk_at(i, local, x, z, vx, vz);
    add_layer_sample(t, zp, z, scene_.mass * vx * vx, scene_.mass * vz * vz, scene_.layer);
    momentum += scene_.mass * vz;
    profile_.add(z);
  }
  profile_.end_frame();
  t.samples += 1;
  t.momentum_samples += momentum;
  t.momentum2_samples += momentum * momentum;
  measured_time_ += frame_abs_ - before_abs;
  ++frame_;
  if (this->tau() - block_start_tau_ >= kBlockTau) close_block();  // (`tau` here is the step)
  // (time_per_tau_ stays as the transient measured it: see restart_statistics)
}

Snapshot LiveSimulation::snapshot() const {
  const Engine& e = *engine_;
  const double local = frame_abs_ - e.time_offset();
  Snapshot snap = make_snapshot(FrameView{e, local, frame_, true, e.tally(), dwell_, z_ref_}, measured_time_);
  snap.tau = tau();
  snap.live = true;
  snap.settling = settling();
  snap.settling_left = settling_left();
  snap.L_error = mean_height().error;
  snap.sigma_error = height_sigma().error;
  snap.T_ratio_error = temperature_ratio().error;
  const LiveEstimate force = force_balance(), teff = effective_over_piston_temperature();
  snap.force_balance = force.value;
  snap.force_balance_error = force.error;
  snap.teff_over_tp = teff.value;
  snap.teff_over_tp_error = teff.error;
  if (!settling()) profile_.fill(snap, scene_, tau() - restart_tau_);
  return snap;
}

void LiveSimulation::set(const std::string& key, double value) {
  if (!find_live_slider(key)) {
    std::string keys;
    for (const auto& slider : live_sliders()) keys += (keys.empty() ? "" : ", ") + std::string(slider.key);
    throw InputError("'" + key + "' is not a live parameter (allowed: " + keys + ")");
  }
  SceneParams s = scene_;
  set_scene_key(s, key, format_number(value));
  const LiveSegment seg = current();
  if (seg.tau >= kMinSegmentTau) segments_.push_back(seg);
  rebuild(s, true);
}

void LiveSimulation::apply(const SceneParams& scene) {
  // a preset is a new scene: a fresh start, so it shows its own steady state at once (a bad
  // scene is refused by rebuild before anything changes)
  check_live_scene(scene);
  segments_.clear();
  rebuild(scene, false);
}

void LiveSimulation::reset() {
  segments_.clear();
  rebuild(scene_, false);
}

void LiveSimulation::reseed(std::uint64_t seed) {
  SceneParams s = scene_;
  s.seed = seed;
  segments_.clear();
  rebuild(s, false);
}

namespace {

// T_eff over the mass interval from segment a to b (see effective_temperature), and T_eff
// over the two segments' mean T_P, with errors from the segments' in quadrature.
struct IntervalTemperature {
  LiveEstimate teff, teff_over_tp;
};

// sigma_Z^2's mean over the mass interval from its two ends: -dL/dM's secant is exactly that
// mean in equilibrium (dL/dM = -sigma^2 g0/T). The geometric mean overestimates it and the
// mean for sigma^2 ~ 1/M, s_a s_b ln(s_a/s_b)/(s_a - s_b), underestimates it by about as
// much (1.4% and 1.6% for masses a factor 2 apart on the exact law); their average is within
// 1% for masses up to a factor 2 apart.
double interval_mean_variance(double sa, double sb) {
  if (!(std::fabs(sa - sb) > 1e-12 * sa)) return sa;
  return (std::sqrt(sa * sb) + sa * sb * std::log(sa / sb) / (sa - sb)) / 2;
}

IntervalTemperature interval_temperature(const LiveSegment& a, const LiveSegment& b, double mass, double gravity) {
  IntervalTemperature out;
  const double dL_dM = (b.L - a.L) / ((b.mass_ratio - a.mass_ratio) * mass);
  if (!(dL_dM < 0)) return out;
  const double mean_s2 = interval_mean_variance(a.sigma * a.sigma, b.sigma * b.sigma);
  const double teff = -gravity * mean_s2 / dL_dM;
  const double rel_slope = std::hypot(a.L_error, b.L_error) / std::fabs(b.L - a.L);
  const double rel_sigma = std::hypot(a.sigma_error / a.sigma, b.sigma_error / b.sigma);  // (each sigma^2 weighs ~1/2)
  const double rel_teff = std::hypot(rel_slope, rel_sigma);
  out.teff = {teff, teff * rel_teff};
  const double tp = (a.T_P + b.T_P) / 2, tp_error = std::hypot(a.T_P_error, b.T_P_error) / 2;
  out.teff_over_tp = {teff / tp, teff / tp * std::hypot(rel_teff, tp_error / tp)};
  return out;
}

// The last segment at another M/m and the current one (nothing until both exist).
IntervalTemperature interval_so_far(const LiveSimulation& live) {
  const LiveSegment now = live.current();
  if (now.tau < kMinSegmentTau) return {};
  const auto& segments = live.segments();
  for (auto it = segments.rbegin(); it != segments.rend(); ++it)
    if (it->mass_ratio != now.mass_ratio && it->scene == now.scene)
      return interval_temperature(*it, now, live.scene().mass, live.scene().gravity);
  return {};
}

}  // namespace

LiveEstimate LiveSimulation::effective_temperature() const {
  return interval_so_far(*this).teff;
}

LiveEstimate LiveSimulation::effective_over_piston_temperature() const {
  return interval_so_far(*this).teff_over_tp;
}

}  // namespace vp
